// The ingest benchmark's DDS Security figures: end-to-end ingest and the map_query round trip of
// one vendor without and with DDS Security (--security PKI), measured in the same run and
// printed side by side against the targets (<= 30 % throughput cost, <= 2x round trip).
#ifndef PLACEGRAPH_BENCH_INGEST_SECURITY_COMPARISON_H_
#define PLACEGRAPH_BENCH_INGEST_SECURITY_COMPARISON_H_

#include <string>

#include "bench/ingest/round_trip_floor.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

inline constexpr double kMaxThroughputCost = 0.30;  // issue 25: security costs <= 30 % ingest
inline constexpr double kMaxRoundTripRatio = 2.0;   // and <= 2x the query round trip

struct SecurityComparison {
  transport::Vendor vendor = transport::Vendor::kFastDds;
  double plain_keyframes_per_s = 0;
  double secure_keyframes_per_s = 0;
  RoundTripFigures plain_round_trip;
  RoundTripFigures secure_round_trip;
  double throughput_cost() const { return 1.0 - secure_keyframes_per_s / plain_keyframes_per_s; }
  double round_trip_ratio() const {
    return secure_round_trip.median_us / plain_round_trip.median_us;
  }
  bool meets_target() const {
    return throughput_cost() <= kMaxThroughputCost && round_trip_ratio() <= kMaxRoundTripRatio;
  }
};

// Two lines for people: ingest off | on | cost, round trip off | on | ratio.
std::string FormatComparison(const SecurityComparison& comparison);
// {"dds":"fastdds","plain_keyframes_per_s":...,"secure_keyframes_per_s":...,...}
std::string ComparisonJson(const SecurityComparison& comparison);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_SECURITY_COMPARISON_H_
