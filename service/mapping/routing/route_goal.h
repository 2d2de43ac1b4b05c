// Turns the ends of a route request into nodes of a RouteGraph: node ids, poses snapped to the
// place or junction holding them, categories and object classes as the set of places matching.
// The route handler calls it before each search.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_GOAL_H_
#define PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_GOAL_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "service/core/queries.h"
#include "service/mapping/routing/route_graph.h"
#include "service/mapping/routing/route_options.h"

namespace placegraph::mapping::routing {

// One end of a route as a request names it.
struct RouteEnd {
  core::RouteEndKind by = core::RouteEndKind::kNode;
  NodeRef node;                                   // kNode
  Eigen::Vector2d pose = Eigen::Vector2d::Zero();  // kPose
  std::string category;                           // kCategory
  uint16_t object_class = core::kNoObjectClass;   // kObjectClass
};

// The nodes an end names (one, or every matching place), or why none: kUnknownNode,
// kBadPose (not finite, or farther than max_snap_distance_m from every node), kUnknownCategory,
// kUnknownClass (no live place has it).
struct ResolvedEnd {
  std::vector<uint32_t> nodes;
  core::RouteError error = core::RouteError::kNone;
  std::string message;
  bool ok() const { return error == core::RouteError::kNone; }
};

ResolvedEnd ResolveEnd(const RouteGraph& graph, const RouteEnd& end, const RouteOptions& options);

// The node holding `pose`: the nearest junction within junction_snap_radius_m; else, of the places
// whose padded extent holds it, the one with the nearest centroid; else the nearest node within
// max_snap_distance_m. kNoIndex when none.
uint32_t SnapPose(const RouteGraph& graph, const Eigen::Vector2d& pose, const RouteOptions& options);

// "place:12", "junction:5": how the CLI and messages name a node.
std::string NodeName(NodeRef node);

}  // namespace placegraph::mapping::routing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_GOAL_H_
