// The request/reply round-trip floors of the ingest benchmark, per vendor: map_query calls over
// the transport to a server in a child process (this program again, --role rtt-server), and for
// Cyclone DDS also its own reference, ddsperf ping/pong (cyclonedds-tools) on loopback.
#ifndef PLACEGRAPH_BENCH_INGEST_ROUND_TRIP_FLOOR_H_
#define PLACEGRAPH_BENCH_INGEST_ROUND_TRIP_FLOOR_H_

#include <chrono>
#include <cstddef>
#include <string>

#include "bench/ingest/dds_floor.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct RoundTripFigures {
  double median_us = 0;
  double mean_us = 0;
  size_t round_trips = 0;
};

// One call at a time for `duration` after a first (discovery) call, each timed on its own.
Result<RoundTripFigures> MeasureTransportRoundTrip(const ChildRoleOptions& options,
                                                   std::chrono::milliseconds duration);

// The child's side: serves map_query with an empty reply until SIGTERM; returns 0.
// With `security_dir` (a make-test-pki.sh PKI) it serves as PKI/daemon.
int RunRoundTripServer(transport::Vendor vendor, int domain_id, const std::string& security_dir);

// `ddsperf pong` and `ddsperf ping` (12-byte samples) on `domain_id` for `seconds`; the median is
// the last per-second 50% figure ping reports, the mean its mean. The loopback guard checks
// CYCLONEDDS_URI first when PLACEGRAPH_LOOPBACK_ONLY=1. kUnavailable without ddsperf.
Result<RoundTripFigures> MeasureDdsperfRoundTrip(int domain_id, const std::string& work_dir,
                                                 int seconds);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_ROUND_TRIP_FLOOR_H_
