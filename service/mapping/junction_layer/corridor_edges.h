// The corridor edges between junctions: one per pair a robot walked between, with its travelled
// length and heading change averaged over traversals and how long they took. The junction layer
// keeps one per map.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_CORRIDOR_EDGES_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_CORRIDOR_EDGES_H_

#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "service/core/edge_state.h"
#include "service/core/junction_graph.h"

namespace placegraph::mapping::junction_layer {

class CorridorEdges {
 public:
  // A robot walked from junction `from` to junction `to` (distinct), travelling `length_m` and
  // turning `heading_change_rad` (heading at `to` minus heading at `from`). The edge is kept with
  // its lower id first, so a walk the other way counts with the heading change negated.
  // `seconds`, when known, is how long the walk took. Returns the edge's id (0 when from == to: no edge).
  uint64_t Traverse(uint64_t from, uint64_t to, double length_m, double heading_change_rad,
                    std::optional<double> seconds, std::vector<core::JunctionChange>& changes);
  // Junction `id` is gone: its edges go too.
  void RemoveJunction(uint64_t id, std::vector<core::JunctionChange>& changes);
  // Junction `from` merged into `into`: its edges move to `into`; one between the two is dropped,
  // one `into` already has is folded into it (with its traversal times).
  void MergeJunction(uint64_t from, uint64_t into, std::vector<core::JunctionChange>& changes);

  const std::map<uint64_t, core::CorridorEdge>& edges() const { return edges_; }
  // The timed traversals of edge `id` (edge_id: the layer's id); none when it has none.
  const core::TraversalTimes* TimesOf(uint64_t id) const;

 private:
  // Adds `traversals` traversals of mean length and heading change to `edge`.
  static void Accumulate(core::CorridorEdge& edge, uint32_t traversals, double length_m, double heading_change_rad);

  std::map<uint64_t, core::CorridorEdge> edges_;             // by edge id
  std::map<uint64_t, core::TraversalTimes> times_;           // by edge id, only edges with a timed traversal
  std::map<std::pair<uint64_t, uint64_t>, uint64_t> by_ends_;  // (from, to), from < to -> edge id
  uint64_t next_id_ = 1;
};

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_CORRIDOR_EDGES_H_
