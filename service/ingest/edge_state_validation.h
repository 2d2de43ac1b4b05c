// The stateless rules of a robot's edge state report (topic placegraph/v1/edge_states): its ids
// as every robot sample's, its reason printable text. The daemon's edge state intake checks
// these first; whether the map and edge exist is the edge handler's to say.
#ifndef PLACEGRAPH_SERVICE_INGEST_EDGE_STATE_VALIDATION_H_
#define PLACEGRAPH_SERVICE_INGEST_EDGE_STATE_VALIDATION_H_

#include <optional>

#include "service/core/edge_state.h"
#include "service/ingest/validation.h"

namespace placegraph::ingest {

inline constexpr size_t kMaxEdgeStateReasonBytes = 256;  // EdgeStateReport.reason, string<256>

// The first broken rule (bad_robot_id, bad_map_id; bad_value for a reason that is not at most
// 256 bytes of well-formed UTF-8 without control characters), or nullopt.
std::optional<Rejection> ValidateEdgeStateReport(const core::EdgeStateReport& report, const ValidationOptions& options);

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_EDGE_STATE_VALIDATION_H_
