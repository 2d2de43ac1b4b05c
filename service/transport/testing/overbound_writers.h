// The raw writers of placegraph-overbound-peer: each sends samples that break idl/placegraph.idl's
// bounds to a running placegraphd, then one valid keyframe, and waits until every sample was
// acknowledged at the DDS level (a reader that stalls on a bad sample fails that wait).
// Test tooling for tests/integration/interop_bounds_test.cc only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_TESTING_OVERBOUND_WRITERS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_TESTING_OVERBOUND_WRITERS_H_

#include <cstdint>
#include <string>

#include "service/core/status.h"

namespace placegraph::transport::testing {

struct OverboundOptions {
  int domain_id = 0;
  std::string map_id = "floor-1";       // an existing map
  std::string robot_id = "overbound";   // the robot id every sample carries (within bounds)
  // The one valid keyframe, written last; the bad samples use ids below it.
  uint64_t valid_keyframe_id = 10;
};

// Through Cyclone DDS with an unbounded twin of the IDL: a map id of 107 characters (robot id
// intact), keyframes of 150,000 and 1,500,000 landmark ids (the latter 12 MB), a detection set of
// 5,000 detections, and a map_query request whose client id has 1,000 characters.
Status SendOverboundFromCyclone(const OverboundOptions& options);

// Through the Fast DDS adapter, whose writers copy fields unchecked (Fast DDS checks no sequence
// bound on write): a
// keyframe of 150,000 landmark ids, a keyframe whose tracking state is 7 (outside the enum), and
// a scan of 5,000 beams.
Status SendOverboundFromFastDds(const OverboundOptions& options);

}  // namespace placegraph::transport::testing

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_TESTING_OVERBOUND_WRITERS_H_
