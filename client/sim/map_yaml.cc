#include "client/sim/map_yaml.h"

#include <charconv>
#include <cmath>
#include <map>
#include <vector>

namespace placegraph::sim {
namespace {

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::string_view Unquote(std::string_view s) {
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front()) {
    return s.substr(1, s.size() - 2);
  }
  return s;
}

// Strips a trailing comment that is not inside quotes.
std::string_view StripComment(std::string_view line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

bool ParseDouble(std::string_view text, double& out) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

Status BadField(const std::string& source, const std::string& key, std::string_view value,
                const std::string& expected) {
  return InvalidArgument(source + ": field '" + key + "' must be " + expected + ", got '" +
                         std::string(value) + "'");
}

std::string FormatDouble(double v) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), v);
  std::string s(buffer, ptr);
  // Keep a decimal point so YAML readers see a float.
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

Status MapYaml::Validate() const {
  if (image.empty()) return InvalidArgument("image must not be empty");
  if (!(resolution > 0.0)) return InvalidArgument("resolution must be > 0");
  if (!(free_thresh >= 0.0 && free_thresh < occupied_thresh && occupied_thresh <= 1.0)) {
    return InvalidArgument("thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1");
  }
  if (origin.z() != 0.0) return InvalidArgument("origin yaw must be 0 (rotated maps are not supported)");
  if (mode != "trinary" && mode != "scale") return InvalidArgument("mode must be trinary or scale");
  return Status::Ok();
}

Result<MapYaml> ParseMapYaml(std::string_view text, const std::string& source) {
  std::map<std::string, std::string_view> fields;
  while (!text.empty()) {
    const size_t eol = text.find('\n');
    std::string_view line = Trim(StripComment(text.substr(0, eol)));
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    if (line.empty() || line == "---") continue;
    const size_t colon = line.find(':');
    if (colon == std::string_view::npos) {
      return InvalidArgument(source + ": line '" + std::string(line) + "' is not 'key: value'");
    }
    fields[std::string(Trim(line.substr(0, colon)))] = Trim(line.substr(colon + 1));
  }

  MapYaml yaml;
  for (const char* required : {"image", "resolution", "origin"}) {
    if (!fields.contains(required)) {
      return InvalidArgument(source + ": required field '" + required + "' is missing");
    }
  }
  yaml.image = std::string(Unquote(fields["image"]));
  if (!ParseDouble(fields["resolution"], yaml.resolution)) {
    return BadField(source, "resolution", fields["resolution"], "a number");
  }
  {
    std::string_view list = fields["origin"];
    if (list.size() < 2 || list.front() != '[' || list.back() != ']') {
      return BadField(source, "origin", list, "a list [x, y, yaw]");
    }
    list = list.substr(1, list.size() - 2);
    std::vector<double> values;
    while (true) {
      const size_t comma = list.find(',');
      double v = 0.0;
      if (!ParseDouble(list.substr(0, comma), v)) {
        return BadField(source, "origin", fields["origin"], "a list of three numbers");
      }
      values.push_back(v);
      if (comma == std::string_view::npos) break;
      list = list.substr(comma + 1);
    }
    if (values.size() != 3) return BadField(source, "origin", fields["origin"], "a list of three numbers");
    yaml.origin = Eigen::Vector3d(values[0], values[1], values[2]);
  }
  for (auto [key, target] : {std::pair{"occupied_thresh", &yaml.occupied_thresh},
                             std::pair{"free_thresh", &yaml.free_thresh}}) {
    if (fields.contains(key) && !ParseDouble(fields[key], *target)) {
      return BadField(source, key, fields[key], "a number");
    }
  }
  if (fields.contains("negate")) {
    const std::string_view v = fields["negate"];
    if (v == "0" || v == "false") {
      yaml.negate = false;
    } else if (v == "1" || v == "true") {
      yaml.negate = true;
    } else {
      return BadField(source, "negate", v, "0 or 1");
    }
  }
  if (fields.contains("mode")) yaml.mode = std::string(Unquote(fields["mode"]));
  if (Status s = yaml.Validate(); !s.ok()) return InvalidArgument(source + ": " + s.message());
  return yaml;
}

std::string FormatMapYaml(const MapYaml& yaml) {
  std::string out;
  out += "image: " + yaml.image + "\n";
  out += "mode: " + yaml.mode + "\n";
  out += "resolution: " + FormatDouble(yaml.resolution) + "\n";
  out += "origin: [" + FormatDouble(yaml.origin.x()) + ", " + FormatDouble(yaml.origin.y()) + ", " +
         FormatDouble(yaml.origin.z()) + "]\n";
  out += std::string("negate: ") + (yaml.negate ? "1" : "0") + "\n";
  out += "occupied_thresh: " + FormatDouble(yaml.occupied_thresh) + "\n";
  out += "free_thresh: " + FormatDouble(yaml.free_thresh) + "\n";
  return out;
}

}  // namespace placegraph::sim
