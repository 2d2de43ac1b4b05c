// The end-to-end phase of the ingest benchmark: a real placegraphd process on a fresh database,
// one Client participant per robot, keyframes/s from first publish to the last acknowledgement.
#ifndef PLACEGRAPH_BENCH_INGEST_END_TO_END_H_
#define PLACEGRAPH_BENCH_INGEST_END_TO_END_H_

#include <string>
#include <vector>

#include "bench/ingest/sample_set.h"
#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::bench {

struct EndToEndOptions {
  std::string daemon_path;   // the placegraphd binary
  std::string work_dir;      // holds the database and the daemon's log
  std::string map_id;        // created before publishing
  transport::Vendor vendor = transport::Vendor::kFastDds;
  int domain_id = 0;
  // A deploy/security/make-test-pki.sh PKI: the daemon runs with PKI/daemon (and
  // --auto-create-maps), each robot with PKI/robots/<robot id>, and no CLI participant joins:
  // Cyclone DDS 0.10 takes one identity per domain and process, so give one robot only there.
  // keyframes_stored is then what the acks say. Empty: no DDS Security.
  std::string security_dir;
};

struct EndToEndResult {
  double keyframes_per_second = 0;
  uint64_t keyframes_stored = 0;  // as the daemon's status reports it afterwards
};

Result<EndToEndResult> MeasureEndToEnd(const std::vector<RobotSamples>& samples,
                                       const EndToEndOptions& options);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_INGEST_END_TO_END_H_
