// One drive of a localization sequence on a building's true corridor graph: which edges, where it
// starts (at a node or inside an edge), and the true poses every keyframe spacing along it.
#ifndef PLACEGRAPH_CLIENT_EVAL_CORRIDOR_WALK_H_
#define PLACEGRAPH_CLIENT_EVAL_CORRIDOR_WALK_H_

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "client/eval/true_corridor_graph.h"
#include "client/sim/rng.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct WalkPose {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // true, world metres
  double yaw = 0;                                      // true heading of travel
  size_t segment = 0;                                  // the segment it lies on (a node's pose: the one ending there)
};

struct CorridorWalk {
  bool starts_inside = false;  // true: started inside edges[0] (Eq. 1); false: at nodes[0] (Eq. 3)
  // Travel order. nodes[0] is the start node, or when starts_inside the node behind the start
  // (α_0); segment s runs along edges[s] and ends at nodes[s + 1].
  std::vector<size_t> nodes;
  std::vector<size_t> edges;
  std::vector<WalkPose> poses;      // poses[0] the start, then every spacing, each node's pose included
  std::vector<size_t> node_poses;   // per segment, the index in `poses` of the node it ends at
  double spacing_m = 0.5;           // between poses (the last step before a node may be shorter)
  size_t segments() const { return edges.size(); }
};

struct CorridorWalkOptions {
  int min_edges = 1;                     // edges driven (a started-inside edge counts) ...
  int max_edges = 4;                     // ... drawn uniformly in between
  double start_inside_probability = 0.5; // the rest start at a node
  double min_start_fraction = 0.15;      // a start inside an edge lies this far along it at least ...
  double max_start_fraction = 0.85;      // ... and at most
  double spacing_m = 0.5;                // between keyframes (the paper's captures)

  // Names the broken rule: 1 <= min <= max edges, probability in [0, 1], 0 < fractions < 1 in order, spacing > 0.
  Status Validate() const;
};

// Draws a walk: a start (an edge uniformly, or a node with an edge uniformly), then at each node
// an edge other than the one it came by, uniformly, until the drawn count is driven or a dead end
// stops it early. FAILED_PRECONDITION when the graph has no edge, INVALID_ARGUMENT for bad options.
Result<CorridorWalk> DrawCorridorWalk(const TrueCorridorGraph& graph, const CorridorWalkOptions& options, sim::Rng& rng);

// The walk along given edges from `start_node` (or from `start_fraction` along edges[0] when
// starts_inside, measured from the end it leaves), sampled every spacing_m. INVALID_ARGUMENT when
// consecutive edges do not share a node or an edge is unknown.
Result<CorridorWalk> MakeCorridorWalk(const TrueCorridorGraph& graph, size_t start_node, const std::vector<size_t>& edges,
                                      bool starts_inside, double start_fraction, double spacing_m);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_CORRIDOR_WALK_H_
