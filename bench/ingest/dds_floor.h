// The DDS floor of the ingest benchmark: the same samples delivered publisher to subscriber
// over the transport alone, no validation and no storage.
#ifndef PLACEGRAPH_BENCH_INGEST_DDS_FLOOR_H_
#define PLACEGRAPH_BENCH_INGEST_DDS_FLOOR_H_

#include <vector>

#include "bench/ingest/sample_set.h"
#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

// Keyframes per second received by one subscriber from one publisher participant per robot.
Result<double> MeasureDdsFloor(const std::vector<RobotSamples>& samples, transport::Vendor vendor,
                               int domain_id);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_DDS_FLOOR_H_
