#include "service/daemon/map_snapshot_writer.h"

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
  return store.Flush();
}

}  // namespace placegraph::daemon
