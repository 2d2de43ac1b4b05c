// Refuses a Fast DDS participant QoS that could send traffic beyond 127.0.0.1 (tests, the demo
// and benchmarks must stay on loopback). CheckLoopbackConfinement calls it before any participant
// is created.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_LOOPBACK_GUARD_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_LOOPBACK_GUARD_H_

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds {

// OK when `qos` uses no builtin transport, has at least one user transport, every user transport
// is UDPv4 with an interface whitelist of 127.0.0.1 only, and every initial peer is a loopback
// address. Otherwise kFailedPrecondition saying what is wrong and that
// FASTRTPS_DEFAULT_PROFILES_FILE should name deploy/dds/fastdds_loopback.xml.
Status CheckLoopbackOnly(const eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_LOOPBACK_GUARD_H_
