// Cyclone DDS's own request/reply reference for the query benchmarks: `ddsperf ping` against
// `ddsperf pong` (cyclonedds-tools) on loopback, read as one window per second of ping's report.
#ifndef PLACEGRAPH_BENCH_CLI_DDSPERF_LATENCY_H_
#define PLACEGRAPH_BENCH_CLI_DDSPERF_LATENCY_H_

#include <string>
#include <vector>

#include "service/core/status.h"

namespace placegraph::bench {

// One window's round-trip percentiles in microseconds.
struct LatencyWindow {
  double mean_us = 0;
  double p50_us = 0;
  double p90_us = 0;
  double p99_us = 0;
  size_t count = 0;
};

// `ddsperf pong` and `ddsperf ping` (12-byte samples) on `domain_id` for `seconds`: the per-second
// windows ping prints. Checks the Cyclone loopback confinement first when it is required.
// kUnavailable without ddsperf or when ping reported nothing.
Result<std::vector<LatencyWindow>> MeasureDdsperfWindows(int domain_id, const std::string& work_dir,
                                                         int seconds);

// Round trips (microseconds, in the order measured) cut into windows of `per_window`.
std::vector<LatencyWindow> WindowsOf(const std::vector<double>& micros, size_t per_window);

// The median over windows of each percentile (every window weighs the same, as ddsperf's do).
LatencyWindow MedianWindow(const std::vector<LatencyWindow>& windows);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_CLI_DDSPERF_LATENCY_H_
