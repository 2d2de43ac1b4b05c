// The whole of one map as `placegraph export --format snapshot` writes it and `placegraph import`
// restores it: the daemon's snapshot and import handlers fill and read it, the exporters draw it.
#ifndef PLACEGRAPH_SERVICE_SNAPSHOT_MAP_SNAPSHOT_H_
#define PLACEGRAPH_SERVICE_SNAPSHOT_MAP_SNAPSHOT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "service/core/place_graph.h"
#include "service/core/queries.h"

namespace placegraph::snapshot {

// Whether an edge is blocked, and why (issue 21's blocked edges; filled at merge with routes).
struct EdgeBlock {
  uint64_t edge_id = 0;  // place edge id, or kCorridorEdgeIdBase + corridor edge id
  std::string reason;
  int64_t since_ns = 0;  // when it was marked blocked
  bool operator==(const EdgeBlock&) const = default;
};

// An edge one robot may not use (too narrow, stairs, a door it cannot open).
struct EdgeRestriction {
  std::string robot_id;
  uint64_t edge_id = 0;  // as in EdgeBlock
  std::string reason;
  bool operator==(const EdgeRestriction&) const = default;
};

// What the fleet's traversals of one edge took.
struct TraversalStatistics {
  uint64_t edge_id = 0;  // as in EdgeBlock
  uint64_t count = 0;
  double mean_s = 0, stddev_s = 0, min_s = 0, max_s = 0;
  bool operator==(const TraversalStatistics&) const = default;
};

// An object seen from a corridor edge (the edge_objects table, core::EdgeObject).
struct EdgeObject {
  uint64_t edge_id = 0;
  uint64_t object_id = 0;   // several objects of one class may share an edge
  uint16_t class_id = 0;
  uint64_t reference_node = 0;  // the junction d_n is measured from
  double d_n = 0, d_e = 0;
  int8_t visibility = 0;    // 1 forward, -1 backward, 0 both
  uint32_t observations = 0;
  uint32_t missed_passes = 0;
  bool operator==(const EdgeObject&) const = default;

  static EdgeObject Of(const core::EdgeObject& o) {
    return {o.edge_id, o.object_id, o.class_id, o.reference_junction, o.d_n_m, o.d_e_m, o.visibility, o.observations,
            o.missed_passes};
  }
  core::EdgeObject AsCore() const {
    return {object_id, edge_id, class_id, reference_node, d_n, d_e, visibility, observations, missed_passes};
  }
};

struct MapSnapshot {
  std::string map_id;  // the map it was taken of (an imported map's: the map its snapshot was of)
  // Every place, merged ones too, by id; `objects` by class id, `robots` sorted, `neighbours`
  // left empty (place_edges hold them), the counts 0.
  std::vector<core::PlaceInfo> places;
  std::vector<core::PlaceEdge> place_edges;  // by id, with kind, length, traversals, blocked
  // Every stored keyframe by (robot, id) with the place its row names (0: none): the place
  // membership as the map stores it. landmarks and detections are left 0 (raw input stays out).
  std::vector<core::KeyframeInfo> keyframes;
  std::vector<core::JunctionInfo> junctions;        // by id, each with the place it lies in
  std::vector<core::CorridorEdgeInfo> corridor_edges;  // by id, as stored (kCorridorEdgeIdBase + the layer's id)
  std::vector<EdgeObject> edge_objects;             // by (edge id, object id)
  std::vector<EdgeBlock> blocked;                   // by edge id
  std::vector<EdgeRestriction> restrictions;        // by (robot, edge id)
  std::vector<TraversalStatistics> traversal_statistics;  // by edge id
};

// Puts every list in the order above, so equal maps encode to equal bytes.
void SortSnapshot(MapSnapshot& snapshot);

}  // namespace placegraph::snapshot

#endif  // PLACEGRAPH_SERVICE_SNAPSHOT_MAP_SNAPSHOT_H_
