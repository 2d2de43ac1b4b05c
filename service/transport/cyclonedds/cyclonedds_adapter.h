// The entry points of the Cyclone DDS 0.10 adapter, for create_transport.cc only. No Cyclone or
// generated header is reachable through this one.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CYCLONEDDS_ADAPTER_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CYCLONEDDS_ADAPTER_H_

#include <memory>

#include "service/core/status.h"
#include "service/transport/participant_interface.h"
#include "service/transport/transport_interface.h"

namespace placegraph::transport::cyclonedds {

// Applies the loopback guard when LoopbackRequired(options) (checking CYCLONEDDS_URI, which
// Cyclone reads when the first participant of a domain is made), then creates the participant on
// options.domain_id. Each reader has a thread of its own (not one of Cyclone's), so callbacks may
// create endpoints and Call; a slow callback holds up only its own reader. A writer's
// ClearHistory replaces it by a fresh one (Cyclone has no clear_history). Errors:
// kFailedPrecondition from the guard, kUnavailable when Cyclone refuses the participant (e.g. no
// free participant index or an invalid configuration).
Result<std::unique_ptr<ParticipantInterface>> CreateParticipant(const TransportOptions& options);

// CheckLoopbackOnly(CYCLONEDDS_URI, options.domain_id) (loopback_guard.h).
Status CheckLoopbackConfinement(const TransportOptions& options);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_CYCLONEDDS_ADAPTER_H_
