#include "service/daemon/config_handler.h"

#include <utility>

namespace placegraph::daemon {

ConfigHandler::ConfigHandler(std::vector<options::OptionLine> lines) {
  reply_.entries = std::move(lines);
}

core::ConfigReply ConfigHandler::Handle(const core::ConfigRequest&) const { return reply_; }

}  // namespace placegraph::daemon
