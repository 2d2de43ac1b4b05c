// Refuses a Cyclone DDS configuration that could send traffic beyond 127.0.0.1 (tests, the demo
// and benchmarks must stay on loopback). CheckLoopbackConfinement calls it before any participant
// is created.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_LOOPBACK_GUARD_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_LOOPBACK_GUARD_H_

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::cyclonedds {

// OK when `uri` (the value of CYCLONEDDS_URI, nullptr when unset) selects, for `domain_id`, only
// the lo interface (name "lo" or an address in 127/8, never autodetermined), sets AllowMulticast
// to false, and lists only loopback peers. Otherwise kFailedPrecondition saying what is wrong and
// that CYCLONEDDS_URI should name deploy/dds/cyclonedds_loopback.xml.
Status CheckLoopbackOnly(const char* uri, int domain_id);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_LOOPBACK_GUARD_H_
