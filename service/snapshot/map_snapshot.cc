#include "service/snapshot/map_snapshot.h"

#include <algorithm>
#include <tuple>

namespace placegraph::snapshot {

void SortSnapshot(MapSnapshot& s) {
  const auto by_id = [](auto member) {
    return [member](const auto& a, const auto& b) { return a.*member < b.*member; };
  };
  std::sort(s.places.begin(), s.places.end(), by_id(&core::PlaceInfo::place_id));
  for (core::PlaceInfo& p : s.places) {
    std::sort(p.objects.begin(), p.objects.end(), by_id(&core::ObjectCount::class_id));
    std::sort(p.robots.begin(), p.robots.end());
    p.neighbours.clear();
    p.neighbour_count = 0;
    p.robot_count = 0;
  }
  std::sort(s.place_edges.begin(), s.place_edges.end(), by_id(&core::PlaceEdge::id));
  std::sort(s.keyframes.begin(), s.keyframes.end(), [](const core::KeyframeInfo& a, const core::KeyframeInfo& b) {
    return std::tie(a.robot_id, a.keyframe_id) < std::tie(b.robot_id, b.keyframe_id);
  });
  for (core::KeyframeInfo& k : s.keyframes) k.landmarks = k.detections = 0;
  std::sort(s.junctions.begin(), s.junctions.end(), by_id(&core::JunctionInfo::junction_id));
  std::sort(s.corridor_edges.begin(), s.corridor_edges.end(), by_id(&core::CorridorEdgeInfo::edge_id));
  std::sort(s.edge_objects.begin(), s.edge_objects.end(), [](const EdgeObject& a, const EdgeObject& b) {
    return std::tie(a.edge_id, a.object_id) < std::tie(b.edge_id, b.object_id);
  });
  std::sort(s.blocked.begin(), s.blocked.end(), by_id(&EdgeBlock::edge_id));
  std::sort(s.restrictions.begin(), s.restrictions.end(), [](const EdgeRestriction& a, const EdgeRestriction& b) {
    return std::tie(a.robot_id, a.edge_id) < std::tie(b.robot_id, b.edge_id);
  });
  std::sort(s.traversal_statistics.begin(), s.traversal_statistics.end(), by_id(&TraversalStatistics::edge_id));
}

}  // namespace placegraph::snapshot
