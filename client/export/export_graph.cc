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

// Blocks, restrictions and traversal times, which the snapshot keeps by stored edge id.
void AddEdgeNotes(const snapshot::MapSnapshot& snapshot, ExportGraph& g) {
  std::map<uint64_t, const snapshot::EdgeBlock*> blocks;
  for (const snapshot::EdgeBlock& b : snapshot.blocked) blocks[b.edge_id] = &b;
  std::map<uint64_t, std::string> restricted;
  for (const snapshot::EdgeRestriction& r : snapshot.restrictions) {
    std::string& robots = restricted[r.edge_id];
    robots += (robots.empty() ? "" : ",") + r.robot_id;
  }
  std::map<uint64_t, const snapshot::TraversalStatistics*> times;
  for (const snapshot::TraversalStatistics& t : snapshot.traversal_statistics) times[t.edge_id] = &t;
  for (ExportEdge& e : g.edges) {
    const uint64_t stored = e.layer == ExportEdgeLayer::kPlace      ? e.id
                            : e.layer == ExportEdgeLayer::kCorridor ? core::kCorridorEdgeIdBase + e.id
                                                                    : core::kMembershipEdgeIdBase + e.id;
    if (auto b = blocks.find(stored); b != blocks.end()) {
      e.blocked = true;
      e.blocked_reason = b->second->reason;
    }
    if (auto r = restricted.find(stored); r != restricted.end()) e.restricted_for = r->second;
    if (auto t = times.find(stored); t != times.end()) e.times = t->second;
  }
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
  AddEdgeNotes(snapshot, g);
  return g;
}

std::string NodeCategory(const ExportNode& node) {
  if (node.kind == core::NodeKind::kJunction) return std::string(core::JunctionTypeName(node.junction->type)) + " junction";
  return node.place->category.empty() ? "place" : node.place->category;
}

}  // namespace placegraph::exporting
