// What placegraph-bench-fastdds-raw sends and the Fast DDS settings it sends it with. The defaults
// are plain throughput settings (synchronous writes, no flow controller, the system's socket
// buffers: nothing else measured better consistently, README "Ingest throughput"); each is a flag
// so a setting's effect can be measured on its own.
#ifndef PLACEGRAPH_BENCH_FASTDDS_RAW_RAW_SETTINGS_H_
#define PLACEGRAPH_BENCH_FASTDDS_RAW_RAW_SETTINGS_H_

#include <cstdint>

#include "service/core/status.h"

namespace placegraph::bench::fastdds_raw {

struct RawSettings {
  int robots = 3;                   // publisher participants, each with its own two writers
  int keyframes = 2000;             // sample pairs per publisher
  int keyframe_bytes = 1720;        // payload of the first sample of a pair (a Keyframe's size)
  int detection_bytes = 350;        // payload of the second (a DetectionSet's size)
  int domain_id = 0;
  bool keep_all = true;             // KEEP_ALL (else KEEP_LAST `history`) on writers and readers
  // The writers' KEEP_ALL bound / KEEP_LAST depth and resource limits. A full KEEP_ALL writer
  // waits for its oldest sample's acknowledgement and drops it: the bound is the unacknowledged
  // window. (Readers hold 200000.)
  int history = 200000;
  int heartbeat_ms = 100;           // writers' heartbeat period
  bool asynchronous = false;        // ASYNCHRONOUS_PUBLISH_MODE (else the writing thread sends)
  int socket_buffer_bytes = 0;      // UDP send and receive buffers; 0: the system's default
  bool shared_memory = false;       // add Fast DDS's shared-memory transport beside loopback UDP
  // With `asynchronous`: each publisher participant's flow controller sends at most this many
  // bytes per 10 ms (0: no flow controller, Fast DDS's default asynchronous thread).
  int flow_bytes_per_10ms = 0;

  Status Validate() const;
};

}  // namespace placegraph::bench::fastdds_raw

#endif  // PLACEGRAPH_BENCH_FASTDDS_RAW_RAW_SETTINGS_H_
