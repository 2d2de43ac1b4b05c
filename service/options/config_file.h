// A config file of `key = value` lines, read into settings that an option table then applies.
// placegraphd reads its --config FILE with it; the deploy test reads deploy/placegraphd.conf.
#ifndef PLACEGRAPH_SERVICE_OPTIONS_CONFIG_FILE_H_
#define PLACEGRAPH_SERVICE_OPTIONS_CONFIG_FILE_H_

#include <string>
#include <string_view>
#include <vector>

#include "service/core/status.h"

namespace placegraph::options {

// One `key = value` line.
struct ConfigSetting {
  std::string key;
  std::string value;
  std::string where;  // "FILE:LINE", for messages
};

// Reads `text` (named `name` in messages): one `key = value` a line, spaces around both trimmed;
// `#` starts a comment to the end of the line; blank lines are skipped.
// Errors: kInvalidArgument "NAME:LINE: expected `key = value`" for any other line.
Result<std::vector<ConfigSetting>> ParseConfigText(std::string_view text, const std::string& name);

// ParseConfigText of the file at `path`. Errors: kInvalidArgument when it cannot be read.
Result<std::vector<ConfigSetting>> ReadConfigFile(const std::string& path);

}  // namespace placegraph::options

#endif  // PLACEGRAPH_SERVICE_OPTIONS_CONFIG_FILE_H_
