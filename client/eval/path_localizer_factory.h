// The localizer the daemon's localize handler runs (mapping::localization::LocalizePath on a map
// built by BuildLocalizationMap), as the localization evaluation's LocalizerFactory.
#ifndef PLACEGRAPH_CLIENT_EVAL_PATH_LOCALIZER_FACTORY_H_
#define PLACEGRAPH_CLIENT_EVAL_PATH_LOCALIZER_FACTORY_H_

#include "client/eval/localization_evaluation.h"

namespace placegraph::eval {

// Builds the localization map from the layer once; each call answers one request with the
// localizer's default options (path_localizer_options.h).
LocalizerFactory PathLocalizerFactory();

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_PATH_LOCALIZER_FACTORY_H_
