#include "bench/ingest/vendor_report.h"

#include <cstdio>

#include "bench/ingest/vendor_name.h"

namespace placegraph::bench {
namespace {

std::string Printf(const char* format, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), format, args...);
  return buffer;
}

std::string RoundTripJson(const RoundTripFigures& figures) {
  return Printf("{\"median_us\":%.1f,\"mean_us\":%.1f,\"round_trips\":%zu}", figures.median_us,
                figures.mean_us, figures.round_trips);
}

}  // namespace

bool VendorReport::meets_target() const { return end_to_end_over_lower_floor >= kTargetRatio; }

std::string FormatReport(const VendorReport& r) {
  std::string text = std::string(VendorName(r.vendor)) + ":\n";
  text += Printf("  DDS floor      %10.0f keyframes/s   (publisher process to subscriber process, "
                 "no storage)\n",
                 r.dds_floor_keyframes_per_s);
  text += Printf("  raw DDS floor  %10.0f keyframes/s   (%s)\n", r.raw_floor_keyframes_per_s,
                 r.raw_floor_how.c_str());
  text += Printf("  round trip     %10.1f us median   (map_query over the transport to another "
                 "process, one at a time; mean %.1f us, %zu calls)\n",
                 r.transport_round_trip.median_us, r.transport_round_trip.mean_us,
                 r.transport_round_trip.round_trips);
  if (r.ddsperf_round_trip) {
    text += Printf("  ddsperf        %10.1f us median   (ddsperf ping/pong, 12-byte samples; mean "
                   "%.1f us, %zu round trips)\n",
                   r.ddsperf_round_trip->median_us, r.ddsperf_round_trip->mean_us,
                   r.ddsperf_round_trip->round_trips);
  }
  text += Printf("  end to end     %10.0f keyframes/s   (robots -> placegraphd -> SQLite commit -> "
                 "ack)\n",
                 r.end_to_end_keyframes_per_s);
  text += Printf("  end to end / min(raw DDS, SQLite) = %.2f (target >= %.2f); end to end / DDS "
                 "floor = %.2f; stored %llu of %llu\n",
                 r.end_to_end_over_lower_floor, kTargetRatio, r.end_to_end_over_dds_floor,
                 static_cast<unsigned long long>(r.keyframes_stored),
                 static_cast<unsigned long long>(r.keyframes_expected));
  return text;
}

std::string ReportJson(const VendorReport& r) {
  std::string json = Printf(
      "{\"dds\":\"%s\",\"dds_floor_keyframes_per_s\":%.0f,\"raw_dds_floor_keyframes_per_s\":%.0f,"
      "\"end_to_end_keyframes_per_s\":%.0f,\"end_to_end_over_lower_floor\":%.3f,"
      "\"end_to_end_over_dds_floor\":%.3f,\"meets_target\":%s,\"all_stored\":%s,"
      "\"round_trip_floor\":",
      VendorName(r.vendor), r.dds_floor_keyframes_per_s, r.raw_floor_keyframes_per_s,
      r.end_to_end_keyframes_per_s, r.end_to_end_over_lower_floor, r.end_to_end_over_dds_floor,
      r.meets_target() ? "true" : "false",
      r.all_stored() ? "true" : "false");
  json += RoundTripJson(r.transport_round_trip);
  if (r.ddsperf_round_trip) json += ",\"ddsperf_round_trip\":" + RoundTripJson(*r.ddsperf_round_trip);
  return json + "}";
}

}  // namespace placegraph::bench
