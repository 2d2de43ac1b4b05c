#include "service/daemon/junctions_handler.h"

#include <algorithm>

#include "service/core/junction_graph.h"
#include "service/mapping/grid_forks/prior_matching.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::daemon {

Result<storage::StoredJunctionLayer> ListJunctionLayerWithPrior(storage::MapStoreInterface& store,
                                                                const std::string& map_id) {
  Result<storage::StoredJunctionLayer> observed = store.ListJunctionLayer(map_id);
  if (!observed.ok()) return observed;
  Result<storage::PriorLayer> prior = store.LoadPriorLayer(map_id);
  if (!prior.ok()) return prior.status();
  if (prior->junctions.empty()) return observed;
  mapping::grid_forks::MergedJunctionLayer merged = mapping::grid_forks::MergePriorLayer(
      observed->junctions, observed->edges, prior->junctions, prior->corridors, mapping::grid_forks::PriorMatchOptions{});
  // The observed edges keep their ids in the merge, so their objects stand as they are.
  return storage::StoredJunctionLayer{std::move(merged.junctions), std::move(merged.edges),
                                      std::move(observed->edge_objects)};
}

Result<std::optional<storage::StoredEdge>> LoadEdgeWithPrior(storage::MapStoreInterface& store,
                                                             const std::string& map_id, uint64_t edge_id) {
  Result<std::optional<storage::StoredEdge>> stored = store.LoadEdge(map_id, edge_id);
  if (!stored.ok() || stored->has_value()) return stored;
  // Prior corridors live in the prior tables, not the edge table: only such an id is looked for.
  if (edge_id <= core::kPriorIdBase || edge_id >= core::kCorridorEdgeIdBase) return stored;
  Result<storage::StoredJunctionLayer> layer = ListJunctionLayerWithPrior(store, map_id);
  if (!layer.ok()) return layer.status();
  for (const core::CorridorEdgeInfo& e : layer->edges) {
    if (e.edge_id != edge_id) continue;
    storage::StoredEdge edge{edge_id, core::NodeKind::kJunction, e.from_id, core::NodeKind::kJunction, e.to_id,
                             e.length_m, e.traversals, false};
    Result<std::vector<core::EdgeState>> states = store.ListEdgeStates(map_id);
    if (!states.ok()) return states.status();
    for (const core::EdgeState& s : *states) {
      if (s.edge_id == edge_id) edge.blocked = s.blocked;
    }
    return std::optional(edge);
  }
  return std::optional<storage::StoredEdge>();
}

core::JunctionsReply JunctionsHandler::Handle(const core::JunctionsRequest& request) const {
  core::JunctionsReply reply;
  Result<storage::StoredJunctionLayer> layer = ListJunctionLayerWithPrior(*store_, request.map_id);
  if (!layer.ok()) {
    reply.status = layer.status();
    return reply;
  }
  reply.junction_count = static_cast<uint32_t>(layer->junctions.size());
  reply.edge_count = static_cast<uint32_t>(layer->edges.size());
  layer->junctions.resize(std::min(layer->junctions.size(), transport::idl::kMaxJunctions));
  layer->edges.resize(std::min(layer->edges.size(), transport::idl::kMaxCorridorEdges));
  reply.junctions = std::move(layer->junctions);
  reply.edges = std::move(layer->edges);
  return reply;
}

}  // namespace placegraph::daemon
