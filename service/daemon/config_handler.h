// Answers the `config` service (`placegraph config`): the options this daemon runs with, one entry
// per config-file key, in --print-config's order. Daemon serves it; the options never change.
#ifndef PLACEGRAPH_SERVICE_DAEMON_CONFIG_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_CONFIG_HANDLER_H_

#include <vector>

#include "service/core/queries.h"
#include "service/options/option_table.h"

namespace placegraph::daemon {

class ConfigHandler {
 public:
  // `lines`: DescribeDaemonOptions of the options the daemon started with.
  explicit ConfigHandler(std::vector<options::OptionLine> lines);

  // Every line as an entry. Thread-safe (it only reads). A value too long for the wire (a path
  // over 1,024 bytes) makes the transport answer kInternal naming the entry, never a cut value.
  core::ConfigReply Handle(const core::ConfigRequest& request) const;

 private:
  core::ConfigReply reply_;
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_CONFIG_HANDLER_H_
