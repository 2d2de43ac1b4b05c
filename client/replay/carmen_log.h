// A CARMEN text log as placegraph-replay-carmen reads it: its PARAM lines and its laser scans
// (FLASER, ROBOTLASER1) with their SLAM-corrected poses; a malformed laser line is kept as an
// error with its line number and counted, never fatal. The replay planner reads the result.
#ifndef PLACEGRAPH_CLIENT_REPLAY_CARMEN_LOG_H_
#define PLACEGRAPH_CLIENT_REPLAY_CARMEN_LOG_H_

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "service/core/status.h"

namespace placegraph::replay {

// A ROBOTLASER1 line's own statement of its beams (FLASER lines carry none).
struct StatedGeometry {
  double start_angle_rad = 0.0;
  double fov_rad = 0.0;
  double resolution_rad = 0.0;
  double max_range_m = 0.0;
};

struct CarmenScan {
  size_t line = 0;                // 1-based line of the log
  bool robot_laser = false;       // ROBOTLASER1 (with `stated`), else FLASER
  StatedGeometry stated;          // ROBOTLASER1 only
  std::vector<float> ranges_m;    // as logged: no-return beams hold the scanner's maximum code
  double x = 0.0, y = 0.0, theta = 0.0;  // corrected pose: FLASER the robot's, ROBOTLASER1 the laser's
  double timestamp_s = 0.0;       // the line's timestamp (0 when the line has none)
};

struct LineError {
  size_t line = 0;      // 1-based
  std::string message;  // "FLASER: 180 beams need 189 fields, got 150"
};

struct CarmenLog {
  std::map<std::string, std::string> params;  // PARAM name -> value (the last line wins)
  std::vector<CarmenScan> scans;              // FLASER and ROBOTLASER1 lines, in log order
  std::vector<LineError> errors;              // malformed PARAM, FLASER and ROBOTLASER1 lines
  size_t lines = 0;                           // lines read
  size_t ignored_lines = 0;                   // other messages (ODOM, NEFF, ...), comments, blanks

  // The PARAM value as a number, or `fallback` when absent or not a number.
  double NumericParam(const std::string& name, double fallback) const;
};

// Reads a log line by line. Lines are parsed as they come, so a log is read in one pass.
class CarmenLogParser {
 public:
  // Parses one line (the next line number), recording a scan, a parameter or an error.
  void AddLine(std::string_view line);
  const CarmenLog& log() const { return log_; }
  CarmenLog Take() { return std::move(log_); }

 private:
  CarmenLog log_;
};

// Every line of `text` through a CarmenLogParser (tests, small logs).
CarmenLog ParseCarmenLog(std::string_view text);

// The log at `path`, gzip'd or plain. Errors: the file's (cannot open, corrupt gzip stream);
// malformed lines are in CarmenLog::errors, not errors of the read.
Result<CarmenLog> ReadCarmenLog(const std::filesystem::path& path);

}  // namespace placegraph::replay

#endif  // PLACEGRAPH_CLIENT_REPLAY_CARMEN_LOG_H_
