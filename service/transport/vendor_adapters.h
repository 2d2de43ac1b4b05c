// The entry points of the two vendor adapters, implemented in fastdds/ and cyclonedds/ (their
// participant.cc), for create_transport.cc and the raw test peers only. No vendor or generated
// header is reachable through this one.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_VENDOR_ADAPTERS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_VENDOR_ADAPTERS_H_

#include <memory>

#include "service/core/status.h"
#include "service/transport/participant_interface.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport {

namespace fastdds {
// Loads the XML profiles (FASTRTPS_DEFAULT_PROFILES_FILE), applies the loopback guard when
// LoopbackRequired(options), and creates the participant on options.domain_id. Its callbacks run
// on Fast DDS receive threads, which must not create entities or wait for a reply. Errors:
// kFailedPrecondition from the guard or the profiles, kUnavailable when Fast DDS refuses.
Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(const TransportOptions& options);

// Loads the XML profiles and checks the default participant QoS against CheckLoopbackOnly.
Status CheckLoopbackConfinement(const TransportOptions& options);
}  // namespace fastdds

namespace cyclonedds {
// Applies the loopback guard when LoopbackRequired(options) (checking CYCLONEDDS_URI, which
// Cyclone reads when the first participant of a domain is made), then creates the participant on
// options.domain_id. Each reader has a thread of its own (not one of Cyclone's), so callbacks may
// create endpoints and Call; a slow callback holds up only its own reader. A writer's
// ClearHistory replaces it by a fresh one (Cyclone has no clear_history). Errors:
// kFailedPrecondition from the guard, kUnavailable when Cyclone refuses the participant (e.g. no
// free participant index or an invalid configuration).
Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(const TransportOptions& options);

// CheckLoopbackOnly(CYCLONEDDS_URI, options.domain_id) (cyclonedds/loopback_guard.h).
Status CheckLoopbackConfinement(const TransportOptions& options);
}  // namespace cyclonedds

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_VENDOR_ADAPTERS_H_
