// A small map snapshot for the codec's and the exporters' tests: two rooms and a corridor, three
// junctions, a merged place, keyframes of two robots.
#ifndef PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_TEST_DATA_H_
#define PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_TEST_DATA_H_

#include "service/core/junction_graph.h"
#include "service/snapshot/map_snapshot.h"

namespace placegraph::snapshot {

inline core::PlaceInfo TestPlace(uint64_t id, std::string category, double x, double y, uint32_t keyframes) {
  core::PlaceInfo p;
  p.place_id = id;
  p.category = std::move(category);
  p.keyframes = keyframes;
  p.centroid_x = x;
  p.centroid_y = y;
  p.min_x = x - 1.5;
  p.min_y = y - 1.25;
  p.max_x = x + 1.5;
  p.max_y = y + 1.25;
  return p;
}

inline core::KeyframeInfo TestKeyframe(std::string robot, uint64_t id, uint64_t place, double x, double y) {
  core::KeyframeInfo k;
  k.robot_id = std::move(robot);
  k.keyframe_id = id;
  k.stamp_ns = static_cast<int64_t>(id) * 100'000'000;
  k.pose = core::Pose::Planar(x, y, 0.3);
  k.place_id = place;
  return k;
}

inline MapSnapshot TestSnapshot() {
  MapSnapshot s;
  s.map_id = "office";
  s.places.push_back(TestPlace(1, "kitchen", 2.0, 3.0, 2));
  s.places[0].objects = {{72, 2, 2}, {45, 1, 1}};  // refrigerator, bowl
  s.places[0].robots = {"r1"};
  s.places.push_back(TestPlace(2, "corridor", 8.0, 3.0, 2));
  s.places[1].robots = {"r1", "r2"};
  s.places.push_back(TestPlace(3, "office", 14.0, 3.0, 1));
  s.places[2].robots = {"r2"};
  s.places.push_back(TestPlace(4, "", 13.0, 2.0, 0));
  s.places[3].merged_into_id = 3;
  s.place_edges.push_back({1, 1, 2, core::EdgeKind::kTraversed, 6.0, 3, false});
  s.place_edges.push_back({2, 2, 3, core::EdgeKind::kStrong, 6.0, 1, true});
  s.keyframes = {TestKeyframe("r1", 1, 1, 1.5, 3.0), TestKeyframe("r1", 2, 1, 2.5, 3.0),
                 TestKeyframe("r1", 3, 2, 7.0, 3.0),  TestKeyframe("r2", 1, 2, 9.0, 3.0),
                 TestKeyframe("r2", 2, 3, 14.0, 3.0), TestKeyframe("r2", 3, 0, 15.0, 3.0)};
  s.junctions.push_back({1, core::JunctionType::kEnd, 5.0, 3.0, 4, 2});
  s.junctions.push_back({2, core::JunctionType::kT, 8.0, 3.0, 7, 2});
  s.junctions.push_back({3, core::JunctionType::kL, 11.0, 3.0, 2, 0});
  s.corridor_edges.push_back({core::kCorridorEdgeIdBase + 1, 1, 2, 3.1, 0.0, 2});
  s.corridor_edges.push_back({core::kCorridorEdgeIdBase + 2, 2, 3, 2.9, 1.5707963267948966, 1});
  return s;
}

}  // namespace placegraph::snapshot

#endif  // PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_TEST_DATA_H_
