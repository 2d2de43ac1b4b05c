// The path localizer's parameters as placegraphd options (`localize.gamma1 = 0.005` in a config
// file, `--localize.gamma1`): their keys and comments, for DaemonOptionTable.
#ifndef PLACEGRAPH_SERVICE_DAEMON_LOCALIZE_OPTIONS_H_
#define PLACEGRAPH_SERVICE_DAEMON_LOCALIZE_OPTIONS_H_

#include "service/core/status.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/options/option_table.h"

namespace placegraph::daemon {

// One option per member of mapping::localization::PathLocalizerOptions, keyed by its name.
const options::OptionTable<mapping::localization::PathLocalizerOptions>& LocalizeOptionTable();

// Validate(), its message opening with the broken member ("gamma1 must be ..."), as the daemon's
// other parts do, so DaemonOptions::Validate names the key.
Status ValidateLocalizeOptions(const mapping::localization::PathLocalizerOptions& options);

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_LOCALIZE_OPTIONS_H_
