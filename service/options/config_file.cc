#include "service/options/config_file.h"

#include <fstream>
#include <sstream>

namespace placegraph::options {
namespace {

std::string_view Trimmed(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

Result<std::vector<ConfigSetting>> ParseConfigText(std::string_view text, const std::string& name) {
  std::vector<ConfigSetting> settings;
  int number = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++number;
    if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    if (Trimmed(line).empty()) continue;
    const std::string where = name + ":" + std::to_string(number);
    const auto equals = line.find('=');
    const std::string_view key = equals == std::string_view::npos ? std::string_view() : Trimmed(line.substr(0, equals));
    if (key.empty()) return InvalidArgument(where + ": expected `key = value`");
    settings.push_back({std::string(key), std::string(Trimmed(line.substr(equals + 1))), where});
  }
  return settings;
}

Result<std::vector<ConfigSetting>> ReadConfigFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InvalidArgument("cannot read config file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseConfigText(text.str(), path);
}

}  // namespace placegraph::options
