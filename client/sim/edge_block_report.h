// placegraph-sim --block-edge-after KF:EDGE: the first robot reports a corridor blocked
// (Client::PublishEdgeState) once it has published keyframe KF, as a robot finding its way barred.
#ifndef PLACEGRAPH_CLIENT_SIM_EDGE_BLOCK_REPORT_H_
#define PLACEGRAPH_CLIENT_SIM_EDGE_BLOCK_REPORT_H_

#include <cstdint>
#include <string>
#include <string_view>

#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct EdgeBlockAfter {
  uint64_t keyframe_id = 0;  // reported right after this keyframe of the robot is published
  uint64_t edge_id = 0;      // a stored edge id, as `placegraph junctions` and `edge list` give them
  std::string reason = "blocked, reported by placegraph-sim";
};

// "KF:EDGE", both whole numbers >= 1. INVALID_ARGUMENT saying the form otherwise.
Result<EdgeBlockAfter> ParseEdgeBlockAfter(std::string_view text, std::string reason);

// The report the robot sends after `keyframe`: its map, robot and stamp, the edge blocked.
core::EdgeStateReport BlockReport(const EdgeBlockAfter& block, const core::Keyframe& keyframe);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_EDGE_BLOCK_REPORT_H_
