// How the CLI writes numbers and times in table cells, the same way in every command.
// Used by the command files; JSON output keeps raw numbers instead.
#ifndef PLACEGRAPH_CLIENT_CLI_CELL_FORMAT_H_
#define PLACEGRAPH_CLIENT_CLI_CELL_FORMAT_H_

#include <cstdint>
#include <string>

namespace placegraph::cli {

// Fixed-point with `digits` decimals ("1.50"); "nan" / "inf" / "-inf" for non-finite values.
std::string FormatFixed(double value, int digits);

// A wall-clock time in UTC, "2024-05-01 12:00:00"; "-" for 0 (never set).
std::string FormatUtc(int64_t unix_ns);

// Seconds with millisecond precision ("1714564800.123"), for robot stamps that may be sim time.
std::string FormatStampSeconds(int64_t stamp_ns);

// A duration a person reads at a glance: "42s", "5m 03s", "2h 07m", "3d 04h".
std::string FormatDuration(double seconds);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_CELL_FORMAT_H_
