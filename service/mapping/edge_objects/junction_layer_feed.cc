#include "service/mapping/edge_objects/junction_layer_feed.h"

namespace placegraph::mapping::edge_objects {

std::optional<EdgeGeometry> CorridorEdgeGeometry(const junction_layer::JunctionLayer& layer, uint64_t stored_edge_id) {
  if (stored_edge_id < core::kCorridorEdgeIdBase) return std::nullopt;
  auto edge = layer.edges().find(stored_edge_id - core::kCorridorEdgeIdBase);
  if (edge == layer.edges().end()) return std::nullopt;
  const std::optional<Eigen::Vector2d> from = layer.JunctionPosition(edge->second.from);
  const std::optional<Eigen::Vector2d> to = layer.JunctionPosition(edge->second.to);
  if (!from || !to) return std::nullopt;
  return EdgeGeometry{stored_edge_id, edge->second.from, edge->second.to, *from, *to};
}

void FeedLayerChanges(junction_layer::JunctionLayer& layer, const std::vector<core::JunctionChange>& changes,
                      EdgeObjectLayer& objects) {
  for (const core::JunctionChange& c : changes) {
    if (c.kind == core::JunctionChange::Kind::kEdgeRemoved) objects.RemoveEdge(core::kCorridorEdgeIdBase + c.id);
  }
  for (const junction_layer::Traversal& t : layer.TakeTraversals()) {
    objects.AddTraversal(t.robot_id, core::kCorridorEdgeIdBase + t.edge_id, t.from_junction);
  }
}

}  // namespace placegraph::mapping::edge_objects
