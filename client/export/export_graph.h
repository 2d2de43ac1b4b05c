// The map as one graph of nodes and edges, as the exporters draw it: live places (at their
// centroids) and junctions as nodes; place edges, corridor edges and each junction's membership of
// its place as edges. geojson_writer and dot_writer read it.
#ifndef PLACEGRAPH_CLIENT_EXPORT_EXPORT_GRAPH_H_
#define PLACEGRAPH_CLIENT_EXPORT_EXPORT_GRAPH_H_

#include <cstdint>
#include <string>
#include <vector>

#include "service/core/queries.h"
#include "service/snapshot/map_snapshot.h"

namespace placegraph::exporting {

struct ExportNode {
  core::NodeKind kind = core::NodeKind::kPlace;
  uint64_t id = 0;  // the place's or junction's id
  double x = 0, y = 0;
  const core::PlaceInfo* place = nullptr;        // kPlace: the snapshot's place
  const core::JunctionInfo* junction = nullptr;  // kJunction: the snapshot's junction
};

enum class ExportEdgeLayer : uint8_t { kPlace = 0, kCorridor, kMembership };

struct ExportEdge {
  ExportEdgeLayer layer = ExportEdgeLayer::kPlace;
  uint64_t id = 0;         // place edge id, corridor edge id (the layer's, as `junctions` lists it), or the junction's id
  size_t from = 0, to = 0;  // indices into ExportGraph::nodes
  std::string kind;        // "WEAK", "STRONG", "TRAVERSED" (place edges), "CORRIDOR", "MEMBERSHIP"
  double length_m = 0;     // stored length; membership: junction to place centroid
  uint32_t traversals = 0;
  bool blocked = false;
  std::string blocked_reason;
  std::string restricted_for;  // robots that may not use it, comma-separated ("" none)
  const snapshot::TraversalStatistics* times = nullptr;  // learned traversal times, null when none
};

struct ExportGraph {
  std::string map_id;
  std::vector<ExportNode> nodes;  // live places by id, then junctions by id
  std::vector<ExportEdge> edges;  // place edges by id, corridor edges by id, memberships by junction id
};

// The graph of `snapshot`, which outlives it (nodes point into it). Place edges touching a merged
// place and junctions' memberships of a merged or missing place are left out.
ExportGraph BuildExportGraph(const snapshot::MapSnapshot& snapshot);

// "kitchen", "T junction", etc.: the node's category, or its junction type.
std::string NodeCategory(const ExportNode& node);

}  // namespace placegraph::exporting

#endif  // PLACEGRAPH_CLIENT_EXPORT_EXPORT_GRAPH_H_
