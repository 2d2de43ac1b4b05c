// What the ingest benchmark measured for one DDS vendor, and how it prints: a block of lines for
// people and one JSON object per vendor inside the last line. main.cc fills and prints these.
#ifndef PLACEGRAPH_BENCH_INGEST_VENDOR_REPORT_H_
#define PLACEGRAPH_BENCH_INGEST_VENDOR_REPORT_H_

#include <cstdint>
#include <optional>
#include <string>

#include "bench/ingest/round_trip_floor.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

struct VendorReport {
  transport::Vendor vendor = transport::Vendor::kFastDds;
  double dds_floor_keyframes_per_s = 0;  // the product's transport, types and QoS, no storage
  double raw_floor_keyframes_per_s = 0;  // the vendor's own best (raw_floor.h)
  std::string raw_floor_how;             // what measured it
  RoundTripFigures transport_round_trip;            // map_query over the transport
  std::optional<RoundTripFigures> ddsperf_round_trip;  // Cyclone only
  double end_to_end_keyframes_per_s = 0;
  double end_to_end_over_lower_floor = 0;  // against min(SQLite floor, raw DDS floor)
  double end_to_end_over_dds_floor = 0;    // against the product-profile DDS floor
  uint64_t keyframes_stored = 0;
  uint64_t keyframes_expected = 0;
  bool meets_target() const;
  bool all_stored() const { return keyframes_stored == keyframes_expected; }
};

inline constexpr double kTargetRatio = 0.5;  // end to end / lower floor

// The lines for people, one vendor's block.
std::string FormatReport(const VendorReport& report);
// {"dds":"cyclonedds","dds_floor_keyframes_per_s":...,...}
std::string ReportJson(const VendorReport& report);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_VENDOR_REPORT_H_
