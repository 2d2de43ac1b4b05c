#include "bench/fastdds_raw/raw_settings.h"

namespace placegraph::bench::fastdds_raw {

Status RawSettings::Validate() const {
  if (robots < 1) return InvalidArgument("robots must be at least 1");
  if (keyframes < 1) return InvalidArgument("keyframes must be at least 1");
  if (keyframe_bytes < 0 || detection_bytes < 0) return InvalidArgument("sample sizes must be >= 0");
  if (history < 1) return InvalidArgument("history must be at least 1");
  if (heartbeat_ms < 1) return InvalidArgument("heartbeat_ms must be at least 1");
  if (flow_bytes_per_10ms < 0) return InvalidArgument("flow_bytes_per_10ms must be >= 0");
  if (flow_bytes_per_10ms > 0 && !asynchronous) {
    return InvalidArgument("a flow controller needs the asynchronous publish mode");
  }
  if (socket_buffer_bytes < 0) return InvalidArgument("socket_buffer_bytes must be >= 0");
  return Status::Ok();
}

}  // namespace placegraph::bench::fastdds_raw
