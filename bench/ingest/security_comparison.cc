#include "bench/ingest/security_comparison.h"

#include <cstdio>

#include "bench/ingest/vendor_name.h"

namespace placegraph::bench {

std::string FormatComparison(const SecurityComparison& c) {
  char text[512];
  std::snprintf(text, sizeof(text),
                "  %-10s 1 robot, security off %8.0f kf/s   on %10.0f kf/s   cost %5.1f %% (target <= %.0f %%)\n"
                "  %-10s round trip off %8.0f us   on %8.0f us   ratio %5.2fx (target <= %.1fx)\n",
                VendorName(c.vendor), c.plain_keyframes_per_s, c.secure_keyframes_per_s,
                100.0 * c.throughput_cost(), 100.0 * kMaxThroughputCost, "", c.plain_round_trip.median_us,
                c.secure_round_trip.median_us, c.round_trip_ratio(), kMaxRoundTripRatio);
  return text;
}

std::string ComparisonJson(const SecurityComparison& c) {
  char text[512];
  std::snprintf(text, sizeof(text),
                "{\"dds\":\"%s\",\"plain_keyframes_per_s\":%.0f,\"secure_keyframes_per_s\":%.0f,"
                "\"throughput_cost\":%.3f,\"plain_round_trip_median_us\":%.0f,"
                "\"secure_round_trip_median_us\":%.0f,\"round_trip_ratio\":%.2f,"
                "\"meets_target\":%s}",
                VendorName(c.vendor), c.plain_keyframes_per_s, c.secure_keyframes_per_s,
                c.throughput_cost(), c.plain_round_trip.median_us, c.secure_round_trip.median_us,
                c.round_trip_ratio(), c.meets_target() ? "true" : "false");
  return text;
}

}  // namespace placegraph::bench
