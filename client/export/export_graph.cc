#include "client/export/export_graph.h"

#include <cmath>
#include <map>
#include <utility>

#include "service/core/junction_graph.h"

namespace placegraph::exporting {
namespace {

std::string PlaceEdgeKind(core::EdgeKind kind) {
  switch (kind) {
    case core::EdgeKind::kWeak: return "WEAK";
    case core::EdgeKind::kStrong: return "STRONG";
    case core::EdgeKind::kTraversed: return "TRAVERSED";
  }
  return "TRAVERSED";
}

}  // namespace

ExportGraph BuildExportGraph(const snapshot::MapSnapshot& snapshot) {
  ExportGraph g;
  g.map_id = snapshot.map_id;
  std::map<uint64_t, size_t> place_index, junction_index;
  for (const core::PlaceInfo& p : snapshot.places) {
    if (p.merged_into_id != 0) continue;
    place_index[p.place_id] = g.nodes.size();
    g.nodes.push_back({core::NodeKind::kPlace, p.place_id, p.centroid_x, p.centroid_y, &p, nullptr});
  }
  for (const core::JunctionInfo& j : snapshot.junctions) {
    junction_index[j.junction_id] = g.nodes.size();
    g.nodes.push_back({core::NodeKind::kJunction, j.junction_id, j.x, j.y, nullptr, &j});
  }
  for (const core::PlaceEdge& e : snapshot.place_edges) {
    auto from = place_index.find(e.from), to = place_index.find(e.to);
    if (from == place_index.end() || to == place_index.end()) continue;
    g.edges.push_back({ExportEdgeLayer::kPlace, e.id, from->second, to->second, PlaceEdgeKind(e.kind), e.length_m,
                       e.traversals, e.blocked});
  }
  for (const core::CorridorEdgeInfo& e : snapshot.corridor_edges) {
    auto from = junction_index.find(e.from_id), to = junction_index.find(e.to_id);
    if (from == junction_index.end() || to == junction_index.end()) continue;
    g.edges.push_back({ExportEdgeLayer::kCorridor, e.edge_id - core::kCorridorEdgeIdBase, from->second, to->second, "CORRIDOR", e.length_m,
                       e.traversals, false});
  }
  for (const core::JunctionInfo& j : snapshot.junctions) {
    auto place = place_index.find(j.place_id);
    if (place == place_index.end()) continue;
    const ExportNode& p = g.nodes[place->second];
    g.edges.push_back({ExportEdgeLayer::kMembership, j.junction_id, junction_index.at(j.junction_id), place->second,
                       "MEMBERSHIP", std::hypot(j.x - p.x, j.y - p.y), 0, false});
  }
  return g;
}

std::string NodeCategory(const ExportNode& node) {
  if (node.kind == core::NodeKind::kJunction) return std::string(core::JunctionTypeName(node.junction->type)) + " junction";
  return node.place->category.empty() ? "place" : node.place->category;
}

}  // namespace placegraph::exporting
