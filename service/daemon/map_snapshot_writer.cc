#include "service/daemon/map_snapshot_writer.h"

#include <map>

#include "service/daemon/imported_map.h"

namespace placegraph::daemon {
namespace {

storage::StoredPlace StoredPlaceOf(const core::PlaceInfo& p) {
  storage::StoredPlace out;
  out.id = p.place_id;
  out.merged_into = p.merged_into_id;
  out.category = p.category;
  out.centroid = {p.centroid_x, p.centroid_y};
  out.extent = Eigen::AlignedBox2d(Eigen::Vector2d(p.min_x, p.min_y), Eigen::Vector2d(p.max_x, p.max_y));
  out.keyframe_count = p.keyframes;
  for (const core::ObjectCount& o : p.objects) {
    out.object_counts[o.class_id] = o.count;  // class ids were checked when decoded
    out.object_sightings[o.class_id] = o.sightings;
  }
  return out;
}

core::TraversalTimes TimesOf(const snapshot::TraversalStatistics& t) {
  core::TraversalTimes out;
  out.edge_id = t.edge_id;
  out.count = t.count;
  out.sum_s = t.sum_s;
  out.sum_sq_s = t.sum_sq_s;
  out.min_s = t.min_s;
  out.max_s = t.max_s;
  for (size_t b = 0; b < t.histogram.size() && b < out.histogram.size(); ++b) out.histogram[b] = t.histogram[b];
  return out;
}

core::Keyframe KeyframeOf(const std::string& map_id, const core::KeyframeInfo& k) {
  core::Keyframe out;
  out.map_id = map_id;
  out.robot_id = k.robot_id;
  out.keyframe_id = k.keyframe_id;
  out.stamp_ns = k.stamp_ns;
  out.pose = k.pose;
  out.tracking = k.tracking;
  return out;
}

// Blocks, restrictions and traversal times as the snapshot holds them. A block keeps the edge's
// traversal count, so only a robot driving the new map's edge reopens it.
Status WriteEdgeNotes(storage::MapStoreInterface& store, const std::string& map_id, const snapshot::MapSnapshot& snapshot) {
  std::map<uint64_t, uint32_t> traversals;
  for (const core::PlaceEdge& e : snapshot.place_edges) traversals[e.id] = e.traversals;
  for (const core::CorridorEdgeInfo& e : snapshot.corridor_edges) traversals[e.edge_id] = e.traversals;
  for (const snapshot::EdgeBlock& b : snapshot.blocked) {
    const core::EdgeState state{b.edge_id, true, b.reason, b.by, b.since_ns, traversals[b.edge_id]};
    if (Status s = store.SetEdgeState(map_id, state); !s.ok()) return s;
  }
  for (const snapshot::EdgeRestriction& r : snapshot.restrictions) {
    if (Status s = store.SetEdgeRestriction(map_id, {r.edge_id, r.robot_id, r.reason, 0}); !s.ok()) return s;
  }
  for (const snapshot::TraversalStatistics& t : snapshot.traversal_statistics) {
    if (Status s = store.SetEdgeTraversalTimes(map_id, TimesOf(t)); !s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

Status WriteImportedMap(storage::MapStoreInterface& store, const std::string& map_id,
                        const snapshot::MapSnapshot& snapshot) {
  if (Status s = store.CreateMap(map_id); !s.ok()) return s;
  // The marker first: a daemon stopped half-way leaves an imported (partial) map, never one its
  // next start would remap from landmark-less keyframes.
  storage::PlaceGraphUpdate marker;
  marker.map_id = map_id;
  marker.log.push_back(ImportMarker(snapshot.map_id));
  if (Status s = store.EnqueuePlaceGraphUpdate(std::move(marker)); !s.ok()) return s;
  size_t queued = 0;
  for (const core::KeyframeInfo& k : snapshot.keyframes) {
    if (Status s = store.EnqueueKeyframe(KeyframeOf(map_id, k)); !s.ok()) return s;
    if (++queued % kKeyframesPerFlush == 0) {
      if (Status s = store.Flush(); !s.ok()) return s;
    }
  }
  storage::PlaceGraphUpdate layer;
  layer.map_id = map_id;
  layer.replaces_layer = true;
  for (const core::PlaceInfo& p : snapshot.places) layer.places.push_back(StoredPlaceOf(p));
  layer.edges = snapshot.place_edges;
  for (const core::KeyframeInfo& k : snapshot.keyframes) {
    if (k.place_id != 0) layer.keyframe_places.emplace_back(core::KeyframeRef{k.robot_id, k.keyframe_id}, k.place_id);
  }
  layer.junctions.replaces_layer = true;
  layer.junctions.junctions = snapshot.junctions;
  layer.junctions.edges = snapshot.corridor_edges;
  for (const snapshot::EdgeObject& o : snapshot.edge_objects) layer.junctions.edge_objects.push_back(o.AsCore());
  if (Status s = store.EnqueuePlaceGraphUpdate(std::move(layer)); !s.ok()) return s;
  if (Status s = store.Flush(); !s.ok()) return s;
  return WriteEdgeNotes(store, map_id, snapshot);
}

}  // namespace placegraph::daemon
