#include "client/replay/carmen_log.h"

#include <charconv>
#include <cmath>
#include <string>
#include <utility>

#include "client/replay/gzip_lines.h"

namespace placegraph::replay {
namespace {

// The IDL bound of a scan's beams: a longer line could not be sent anyway.
constexpr size_t kMaxBeams = 4096;

std::vector<std::string_view> Fields(std::string_view line) {
  std::vector<std::string_view> fields;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

bool ToDouble(std::string_view text, double& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

bool ToCount(std::string_view text, size_t& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

// Reads the fields a laser line is made of, stopping at the first that is wrong.
class FieldReader {
 public:
  FieldReader(std::string_view kind, const std::vector<std::string_view>& fields) : kind_(kind), fields_(fields) {}

  bool Number(size_t index, const char* what, double& value) {
    if (ToDouble(fields_[index], value) && std::isfinite(value)) return true;
    return Fail(std::string(what) + " '" + std::string(fields_[index]) + "' is not a finite number");
  }
  bool Count(size_t index, const char* what, size_t& value, size_t max) {
    if (!ToCount(fields_[index], value)) {
      return Fail(std::string(what) + " '" + std::string(fields_[index]) + "' is not a count");
    }
    if (value > max) return Fail(std::string(what) + " " + std::to_string(value) + " is above " + std::to_string(max));
    return true;
  }
  bool Need(size_t count, const std::string& what) {
    if (fields_.size() >= count) return true;
    return Fail(what + " need " + std::to_string(count) + " fields, got " + std::to_string(fields_.size()));
  }
  // `n` ranges from `first`: numbers, not NaN, not negative (infinity reads as no return).
  bool Ranges(size_t first, size_t n, std::vector<float>& out) {
    out.resize(n);
    for (size_t b = 0; b < n; ++b) {
      double r = 0.0;
      if (!ToDouble(fields_[first + b], r) || std::isnan(r) || r < 0.0) {
        return Fail("beam " + std::to_string(b) + " reads '" + std::string(fields_[first + b]) +
                    "' (not a range: NaN, negative or no number)");
      }
      out[b] = static_cast<float>(r);
    }
    return true;
  }
  // The optional timestamp at `index`: 0 when the line stops before it.
  double Timestamp(size_t index) const {
    double t = 0.0;
    return index < fields_.size() && ToDouble(fields_[index], t) && std::isfinite(t) ? t : 0.0;
  }
  std::string error() const { return error_; }

 private:
  bool Fail(std::string message) {
    error_ = std::string(kind_) + ": " + std::move(message);
    return false;
  }
  std::string_view kind_;
  const std::vector<std::string_view>& fields_;
  std::string error_;
};

// FLASER n r1 .. rn x y theta odom_x odom_y odom_theta [timestamp host logger_timestamp]
bool ParseFlaser(const std::vector<std::string_view>& f, CarmenScan& scan, std::string& error) {
  FieldReader read("FLASER", f);
  size_t n = 0;
  const bool ok = read.Need(2, "a laser line") && read.Count(1, "beam count", n, kMaxBeams) &&
                  read.Need(2 + n + 6, std::to_string(n) + " beams (ranges, pose, odometry)") &&
                  read.Ranges(2, n, scan.ranges_m) && read.Number(2 + n, "x", scan.x) &&
                  read.Number(3 + n, "y", scan.y) && read.Number(4 + n, "theta", scan.theta);
  if (!ok) {
    error = read.error();
    return false;
  }
  scan.timestamp_s = read.Timestamp(2 + n + 6);
  return true;
}

// ROBOTLASER1 type start fov resolution max_range accuracy remission_mode n r1..rn k m1..mk
//   laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fwd side turn [timestamp host logger]
bool ParseRobotLaser(const std::vector<std::string_view>& f, CarmenScan& scan, std::string& error) {
  FieldReader read("ROBOTLASER1", f);
  size_t n = 0, k = 0;
  StatedGeometry& g = scan.stated;
  const bool ok =
      read.Need(9, "a robot laser line") && read.Number(2, "start angle", g.start_angle_rad) &&
      read.Number(3, "field of view", g.fov_rad) && read.Number(4, "angular resolution", g.resolution_rad) &&
      read.Number(5, "maximum range", g.max_range_m) && read.Count(8, "beam count", n, kMaxBeams) &&
      read.Need(9 + n + 1, std::to_string(n) + " beams (ranges, remission count)") && read.Ranges(9, n, scan.ranges_m) &&
      read.Count(9 + n, "remission count", k, kMaxBeams) &&
      read.Need(10 + n + k + 6, std::to_string(n) + " beams and " + std::to_string(k) + " remissions (poses)") &&
      read.Number(10 + n + k, "laser x", scan.x) && read.Number(11 + n + k, "laser y", scan.y) &&
      read.Number(12 + n + k, "laser theta", scan.theta);
  if (!ok) {
    error = read.error();
    return false;
  }
  scan.robot_laser = true;
  scan.timestamp_s = read.Timestamp(10 + n + k + 11);
  return true;
}

}  // namespace

double CarmenLog::NumericParam(const std::string& name, double fallback) const {
  const auto it = params.find(name);
  double value = 0.0;
  return it != params.end() && ToDouble(it->second, value) && std::isfinite(value) ? value : fallback;
}

void CarmenLogParser::AddLine(std::string_view line) {
  const size_t number = ++log_.lines;
  const std::vector<std::string_view> fields = Fields(line);
  if (fields.empty() || fields[0].front() == '#') {
    ++log_.ignored_lines;
    return;
  }
  const std::string_view kind = fields[0];
  if (kind == "PARAM") {
    if (fields.size() < 3) {
      log_.errors.push_back({number, "PARAM: a name and a value need 3 fields, got " + std::to_string(fields.size())});
      return;
    }
    log_.params[std::string(fields[1])] = std::string(fields[2]);
    return;
  }
  if (kind != "FLASER" && kind != "ROBOTLASER1") {
    ++log_.ignored_lines;
    return;
  }
  CarmenScan scan;
  scan.line = number;
  std::string error;
  if (kind == "FLASER" ? ParseFlaser(fields, scan, error) : ParseRobotLaser(fields, scan, error)) {
    log_.scans.push_back(std::move(scan));
  } else {
    log_.errors.push_back({number, std::move(error)});
  }
}

CarmenLog ParseCarmenLog(std::string_view text) {
  CarmenLogParser parser;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    parser.AddLine(line);
    start = end + 1;
  }
  return parser.Take();
}

Result<CarmenLog> ReadCarmenLog(const std::filesystem::path& path) {
  CarmenLogParser parser;
  Status read = ForEachLine(path, [&](std::string_view line) {
    parser.AddLine(line);
    return true;
  });
  if (!read.ok()) return read;
  return parser.Take();
}

}  // namespace placegraph::replay
