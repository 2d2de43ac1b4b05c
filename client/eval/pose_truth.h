// Ground truth for a map whose simulated run is not at hand (a map read back from a daemon):
// the room at each keyframe's reported pose. `placegraph-eval score` uses it.
#ifndef PLACEGRAPH_CLIENT_EVAL_POSE_TRUTH_H_
#define PLACEGRAPH_CLIENT_EVAL_POSE_TRUTH_H_

#include <cstdint>
#include <map>
#include <vector>

#include "client/sim/world.h"
#include "service/core/place_graph.h"
#include "service/core/queries.h"

namespace placegraph::eval {

// The simulator's rule (RobotOptions::truth_search_radius_m): the room label of the pose's cell,
// else of the nearest labelled cell within `search_radius_m`, else 0. Exact for the simulator's
// driftless poses; with SLAM drift the run's own ground truth is the better source.
std::map<core::KeyframeRef, uint32_t> TrueRoomsAtPoses(const sim::World& world,
                                                       const std::vector<core::KeyframeInfo>& keyframes,
                                                       double search_radius_m = 0.5);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_POSE_TRUTH_H_
