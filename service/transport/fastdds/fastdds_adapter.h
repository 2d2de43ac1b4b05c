// The entry points of the Fast DDS 2.9 adapter, for create_transport.cc only. No Fast DDS or
// generated header is reachable through this one.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_FASTDDS_ADAPTER_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_FASTDDS_ADAPTER_H_

#include <memory>

#include "service/core/status.h"
#include "service/transport/participant_interface.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds {

// Loads the XML profiles (FASTRTPS_DEFAULT_PROFILES_FILE), applies the loopback guard when
// LoopbackRequired(options), and creates the participant on options.domain_id. Its callbacks run
// on Fast DDS receive threads, which must not create entities or wait for a reply. Errors:
// kFailedPrecondition from the guard or the profiles, kUnavailable when Fast DDS refuses.
Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(const TransportOptions& options);

// Loads the XML profiles and checks the default participant QoS against CheckLoopbackOnly.
Status CheckLoopbackConfinement(const TransportOptions& options);

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_FASTDDS_ADAPTER_H_
