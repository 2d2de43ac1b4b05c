// The DDS floor of the ingest benchmark: the same samples delivered over the transport alone, no
// validation and no storage, from one publisher participant per robot (this process) to one
// subscriber in a child process (this program again, --role floor-subscriber). A second process
// keeps the figure a network one for Cyclone DDS, whose participants in one process share one
// domain and deliver to each other without UDP.
#ifndef PLACEGRAPH_BENCH_INGEST_DDS_FLOOR_H_
#define PLACEGRAPH_BENCH_INGEST_DDS_FLOOR_H_

#include <cstddef>
#include <string>
#include <vector>

#include "bench/ingest/sample_set.h"
#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

struct ChildRoleOptions {
  transport::Vendor vendor = transport::Vendor::kFastDds;
  int domain_id = 0;
  std::string self_path;  // this benchmark's binary, started again in a child role
  std::string work_dir;   // the child's output files go here
  std::string security_dir;  // a make-test-pki.sh PKI (round trip: daemon/operator); "" none
};

// Keyframes per second from the first publish to the subscriber's last receipt (both processes
// read the same monotonic clock).
Result<double> MeasureDdsFloor(const std::vector<RobotSamples>& samples,
                               const ChildRoleOptions& options);

// The child's side: subscribes to keyframes and detections, and once `expected` keyframes
// arrived prints "received N last_steady_ns T" and returns 0; 1 when they do not within 120 s.
int RunFloorSubscriber(transport::Vendor vendor, int domain_id, size_t expected);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_DDS_FLOOR_H_
