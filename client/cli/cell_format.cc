#include "client/cli/cell_format.h"

#include <cmath>
#include <cstdio>
#include <ctime>

namespace placegraph::cli {

std::string FormatFixed(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, value);
  return buffer;
}

std::string FormatUtc(int64_t unix_ns) {
  if (unix_ns == 0) return "-";
  // Floor division so times before 1970 still print the right second.
  int64_t seconds = unix_ns / 1'000'000'000;
  if (unix_ns % 1'000'000'000 < 0) --seconds;
  const auto t = static_cast<std::time_t>(seconds);
  std::tm utc{};
  if (gmtime_r(&t, &utc) == nullptr) return std::to_string(unix_ns) + "ns";
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%d %H:%M:%S", &utc);
  return buffer;
}

std::string FormatStampSeconds(int64_t stamp_ns) {
  const bool negative = stamp_ns < 0;
  // Work on the magnitude in unsigned arithmetic so INT64_MIN does not overflow.
  const uint64_t magnitude =
      negative ? uint64_t{0} - static_cast<uint64_t>(stamp_ns) : static_cast<uint64_t>(stamp_ns);
  const uint64_t millis = (magnitude + 500'000) / 1'000'000;
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%s%llu.%03llu", negative ? "-" : "",
                static_cast<unsigned long long>(millis / 1000),
                static_cast<unsigned long long>(millis % 1000));
  return buffer;
}

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return FormatFixed(seconds, 1) + "s";
  const auto total = static_cast<uint64_t>(seconds);
  char buffer[48];
  if (total < 60) {
    std::snprintf(buffer, sizeof(buffer), "%llus", static_cast<unsigned long long>(total));
  } else if (total < 3600) {
    std::snprintf(buffer, sizeof(buffer), "%llum %02llus",
                  static_cast<unsigned long long>(total / 60),
                  static_cast<unsigned long long>(total % 60));
  } else if (total < 86400) {
    std::snprintf(buffer, sizeof(buffer), "%lluh %02llum",
                  static_cast<unsigned long long>(total / 3600),
                  static_cast<unsigned long long>(total % 3600 / 60));
  } else {
    std::snprintf(buffer, sizeof(buffer), "%llud %02lluh",
                  static_cast<unsigned long long>(total / 86400),
                  static_cast<unsigned long long>(total % 86400 / 3600));
  }
  return buffer;
}

}  // namespace placegraph::cli
