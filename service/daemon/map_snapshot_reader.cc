#include "service/daemon/map_snapshot_reader.h"

#include "service/core/junction_graph.h"
#include "service/daemon/imported_map.h"

namespace placegraph::daemon {
namespace {

constexpr uint32_t kKeyframePage = 4096;

// What robots and people said of the map's edges: blocks, restrictions, traversal times.
Status ReadEdgeNotes(storage::MapStoreInterface& store, const std::string& map_id, snapshot::MapSnapshot& s) {
  Result<std::vector<core::EdgeState>> states = store.ListEdgeStates(map_id);
  if (!states.ok()) return states.status();
  for (const core::EdgeState& e : *states) {
    if (e.blocked) s.blocked.push_back({e.edge_id, e.reason, e.changed_ns, e.changed_by});
  }
  Result<std::vector<core::EdgeRestriction>> restrictions = store.ListEdgeRestrictions(map_id);
  if (!restrictions.ok()) return restrictions.status();
  for (const core::EdgeRestriction& r : *restrictions) s.restrictions.push_back({r.robot_id, r.edge_id, r.reason});
  Result<std::vector<core::TraversalTimes>> times = store.ListEdgeTraversalTimes(map_id);
  if (!times.ok()) return times.status();
  for (const core::TraversalTimes& t : *times) {
    s.traversal_statistics.push_back({t.edge_id, t.count, t.MeanS(), t.StddevS(), t.min_s, t.max_s, t.sum_s, t.sum_sq_s,
                                      std::vector<uint32_t>(t.histogram.begin(), t.histogram.end())});
  }
  return Status::Ok();
}

// The map's places, junction layer, edge notes and keyframes into `s`.
Status ReadLayers(storage::MapStoreInterface& store, const std::string& map_id, snapshot::MapSnapshot& s) {
  Result<std::vector<core::PlaceInfo>> places = store.ListPlaces(map_id);
  if (!places.ok()) return places.status();
  Result<std::optional<std::string>> source = ImportedFrom(store, map_id);
  if (!source.ok()) return source.status();
  s.map_id = source->value_or(map_id);
  s.places = std::move(places).value();
  Result<std::vector<core::PlaceEdge>> edges = store.ListPlaceEdges(map_id);
  if (!edges.ok()) return edges.status();
  s.place_edges = std::move(edges).value();
  Result<storage::StoredJunctionLayer> junctions = store.ListJunctionLayer(map_id);
  if (!junctions.ok()) return junctions.status();
  s.junctions = std::move(junctions->junctions);
  s.corridor_edges = std::move(junctions->edges);
  for (const core::EdgeObject& o : junctions->edge_objects) s.edge_objects.push_back(snapshot::EdgeObject::Of(o));
  if (Status st = ReadEdgeNotes(store, map_id, s); !st.ok()) return st;
  // Each robot's keyframes, paged back from the newest.
  Result<std::vector<storage::RobotProgress>> robots = store.ListRobotProgress();
  if (!robots.ok()) return robots.status();
  for (const storage::RobotProgress& robot : *robots) {
    if (robot.map_id != map_id) continue;
    for (uint64_t before = 0;;) {
      Result<std::vector<core::KeyframeInfo>> page = store.TailKeyframes(map_id, robot.robot_id, kKeyframePage, before);
      if (!page.ok()) return page.status();
      if (page->empty()) break;
      before = page->front().keyframe_id;
      for (core::KeyframeInfo& k : *page) {
        k.robot_id = robot.robot_id;
        s.keyframes.push_back(std::move(k));
      }
      if (page->size() < kKeyframePage || before == 0) break;
    }
  }
  return Status::Ok();
}

}  // namespace

// Places, keyframes and the junction layer of one commit: the mapping worker commits while we read.
Result<snapshot::MapSnapshot> ReadMapSnapshot(storage::MapStoreInterface& store, const std::string& map_id) {
  snapshot::MapSnapshot s;
  Status read = store.ReadConsistently([&] { return ReadLayers(store, map_id, s); });
  if (!read.ok()) return read;
  snapshot::SortSnapshot(s);
  return s;
}

}  // namespace placegraph::daemon
