// The raw DDS floors of the ingest benchmark: each vendor's own best throughput on this machine for
// samples of the benchmark's sizes, with none of placegraph's types, QoS or code. Cyclone DDS:
// `ddsperf` (cyclonedds-tools), one `sub` and one `pub` process per robot. Fast DDS:
// placegraph-bench-fastdds-raw (bench/fastdds_raw), a plain publisher/subscriber with
// throughput-oriented settings. Both run inside the loopback profiles like everything else.
#ifndef PLACEGRAPH_BENCH_INGEST_RAW_FLOOR_H_
#define PLACEGRAPH_BENCH_INGEST_RAW_FLOOR_H_

#include <string>

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

struct RawFloorOptions {
  int robots = 3;            // publishers at once
  int keyframes = 2000;      // per publisher (Fast DDS; ddsperf runs for `seconds` instead)
  int keyframe_bytes = 0;    // serialized size of one keyframe
  int detection_bytes = 0;   // serialized size of one detection set
  int domain_id = 0;
  int seconds = 4;           // how long ddsperf publishes
  std::string fastdds_raw_path;  // the placegraph-bench-fastdds-raw binary
  std::string work_dir;          // child logs go here
};

struct RawFloor {
  double keyframes_per_s = 0;  // two samples per keyframe, as the product sends
  std::string how;             // what was run, for the report
};

// The vendor's raw floor. ddsperf cannot alternate sizes, so its samples are the mean of the two
// sizes (the same samples and bytes per keyframe) and keyframes/s is its samples/s / 2, the median
// of its per-second rates after the first. kUnavailable when the program is missing or fails.
Result<RawFloor> MeasureRawFloor(transport::Vendor vendor, const RawFloorOptions& options);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_RAW_FLOOR_H_
