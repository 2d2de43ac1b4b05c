// The corridor graph a building really has: its true junctions (TrueJunctions) as nodes, joined
// where a corridor runs from one to the next. The localization evaluation drives robots along it.
#ifndef PLACEGRAPH_CLIENT_EVAL_TRUE_CORRIDOR_GRAPH_H_
#define PLACEGRAPH_CLIENT_EVAL_TRUE_CORRIDOR_GRAPH_H_

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "client/eval/junction_map_scorer.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct TrueCorridorEdge {
  size_t a = 0, b = 0;                  // node indices, a < b
  std::vector<Eigen::Vector2d> path;    // world points from node a to node b, centre-seeking
  double length_m = 0;                  // of `path`
};

struct TrueCorridorGraph {
  std::vector<JunctionPoint> nodes;          // the true junctions, as given
  std::vector<TrueCorridorEdge> edges;
  std::vector<std::vector<size_t>> incident;  // per node, the edges touching it
};

struct TrueCorridorGraphOptions {
  double clearance_m = 0.25;     // a robot's radius: cells closer to a wall are not driven
  double centre_pull_m = 1.0;    // within this of a wall a step costs more, so paths keep to the middle ...
  double centre_weight = 3.0;    // ... up to 1 + this times its length at the wall
  double snap_radius_m = 1.0;    // a junction off every drivable cell snaps to one this close

  // Names the broken rule: clearance >= 0, pull and snap > 0, weight >= 0.
  Status Validate() const;
};

// How: a Dijkstra from every junction at once over the free cells of the corridor rooms (and
// unlabelled free cells) at least clearance_m from a wall, each cell owned by the junction that
// reaches it first (geodesic Voronoi regions). Two junctions whose regions touch are joined; the
// edge's path is the cheapest one through that contact, within the two regions. So a corridor
// from A past B to C gives A-B and B-C, never A-C. A junction that snaps to no drivable cell has
// no edge. INVALID_ARGUMENT when the options do not validate.
Result<TrueCorridorGraph> BuildTrueCorridorGraph(const sim::World& world, const std::vector<JunctionPoint>& junctions,
                                                 const std::vector<uint32_t>& corridor_labels,
                                                 const TrueCorridorGraphOptions& options);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_TRUE_CORRIDOR_GRAPH_H_
