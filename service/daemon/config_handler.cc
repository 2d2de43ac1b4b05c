#include "service/daemon/config_handler.h"

namespace placegraph::daemon {

ConfigHandler::ConfigHandler(const std::vector<options::OptionLine>& lines) {
  reply_.entries.reserve(lines.size());
  for (const options::OptionLine& line : lines) {
    reply_.entries.push_back({line.key, line.value, line.comment});
  }
}

core::ConfigReply ConfigHandler::Handle(const core::ConfigRequest&) const { return reply_; }

}  // namespace placegraph::daemon
