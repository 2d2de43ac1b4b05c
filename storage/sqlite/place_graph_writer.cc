#include "storage/sqlite/place_graph_writer.h"

#include "storage/sqlite/edge_kind_text.h"

namespace placegraph::storage::sqlite {

Result<std::unique_ptr<PlaceGraphWriter>> PlaceGraphWriter::Create(Database* db) {
  std::unique_ptr<PlaceGraphWriter> writer(new PlaceGraphWriter(db));
  if (Status s = writer->Prepare(); !s.ok()) return s;
  return writer;
}

Status PlaceGraphWriter::Prepare() {
  return db_->PrepareEach({
      {&upsert_place_,
       "INSERT INTO places (map_id, place_id, category, centroid_x, centroid_y, min_x, min_y, "
       "max_x, max_y, keyframe_count, merged_into, created_ns, updated_ns, category_vectors, "
       "category_probability) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?12, ?13, ?14) "
       "ON CONFLICT (map_id, place_id) DO UPDATE SET category = excluded.category, "
       "category_vectors = excluded.category_vectors, category_probability = excluded.category_probability, "
       "centroid_x = excluded.centroid_x, centroid_y = excluded.centroid_y, "
       "min_x = excluded.min_x, min_y = excluded.min_y, max_x = excluded.max_x, "
       "max_y = excluded.max_y, keyframe_count = excluded.keyframe_count, "
       "merged_into = excluded.merged_into, updated_ns = excluded.updated_ns"},
      {&clear_semantics_, "DELETE FROM place_semantics WHERE map_id = ?1 AND place_id = ?2"},
      {&insert_semantics_,
       "INSERT INTO place_semantics (map_id, place_id, class_id, count, sightings) VALUES (?1, ?2, ?3, ?4, ?5)"},
      {&upsert_edge_,
       "INSERT INTO edges (map_id, edge_id, from_kind, from_id, to_kind, to_id, kind, length_m, "
       "likelihood, traversals, blocked) VALUES (?1, ?2, 'PLACE', ?3, 'PLACE', ?4, ?5, ?6, NULL, "
       "?7, ?8) ON CONFLICT (map_id, edge_id) DO UPDATE SET from_id = excluded.from_id, "
       "to_id = excluded.to_id, kind = excluded.kind, length_m = excluded.length_m, "
       "traversals = excluded.traversals, blocked = excluded.blocked"},
      {&set_keyframe_place_,
       "UPDATE keyframes SET place_id = ?1 WHERE map_id = ?2 AND robot_id = ?3 AND keyframe_id = ?4"},
      {&delete_edge_, "DELETE FROM edges WHERE map_id = ?1 AND edge_id = ?2"},
      {&append_log_,
       "INSERT INTO mapping_log (map_id, kind, robot_id, keyframe_id, matched_robot_id, matched_keyframe_id, "
       "scan_id) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)"},
      // Junction edges are not the segmenter's: a rebuilt place layer leaves them.
      {&clear_place_edges_, "DELETE FROM edges WHERE map_id = ?1 AND from_kind = 'PLACE' AND to_kind = 'PLACE'"},
      {&clear_places_, "DELETE FROM places WHERE map_id = ?1"},  // cascades to place_semantics
      // After the new layer's places are written: only rows naming a place it lacks or holds merged
      // (keyframes_by_place finds them without reading the map's other rows).
      {&clear_stale_keyframe_places_,
       "UPDATE keyframes SET place_id = NULL WHERE map_id = ?1 AND place_id IS NOT NULL AND place_id NOT IN "
       "(SELECT place_id FROM places WHERE map_id = ?1 AND merged_into IS NULL)"},
  });
}

Status PlaceGraphWriter::Write(const PlaceGraphUpdate& update, int64_t now_ns) {
  if (update.replaces_layer) {
    for (Statement* clear : {&clear_place_edges_, &clear_places_}) {
      if (Status s = clear->BindText(1, update.map_id).Run(); !s.ok()) return s;
    }
  }
  for (const StoredPlace& place : update.places) {
    if (Status s = WritePlace(update.map_id, place, now_ns); !s.ok()) return s;
  }
  if (update.replaces_layer) {
    if (Status s = clear_stale_keyframe_places_.BindText(1, update.map_id).Run(); !s.ok()) return s;
  }
  for (const core::PlaceEdge& edge : update.edges) {
    if (Status s = WriteEdge(update.map_id, edge); !s.ok()) return s;
  }
  for (const MappingLogEntry& e : update.log) {
    Status s = append_log_.BindText(1, update.map_id)
                   .BindInt64(2, static_cast<int64_t>(e.kind))
                   .BindText(3, e.keyframe.robot_id)
                   .BindUint64(4, e.keyframe.keyframe_id)
                   .BindText(5, e.matched.robot_id)
                   .BindUint64(6, e.matched.keyframe_id)
                   .BindUint64(7, e.scan_id)
                   .Run();
    if (!s.ok()) return s;
  }
  for (uint64_t edge_id : update.removed_edges) {
    if (Status s = delete_edge_.BindText(1, update.map_id).BindUint64(2, edge_id).Run(); !s.ok()) return s;
  }
  for (const auto& [keyframe, place_id] : update.keyframe_places) {
    if (place_id == 0) {
      set_keyframe_place_.BindNull(1);
    } else {
      set_keyframe_place_.BindUint64(1, place_id);
    }
    Status s = set_keyframe_place_.BindText(2, update.map_id)
                   .BindText(3, keyframe.robot_id)
                   .BindUint64(4, keyframe.keyframe_id)
                   .Run();
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status PlaceGraphWriter::WritePlace(const std::string& map_id, const StoredPlace& place,
                                    int64_t now_ns) {
  const bool has_extent = !place.extent.isEmpty();
  upsert_place_.BindText(1, map_id)
      .BindUint64(2, place.id)
      .BindText(3, place.category)
      .BindDouble(4, place.centroid.x())
      .BindDouble(5, place.centroid.y())
      .BindDouble(6, has_extent ? place.extent.min().x() : place.centroid.x())
      .BindDouble(7, has_extent ? place.extent.min().y() : place.centroid.y())
      .BindDouble(8, has_extent ? place.extent.max().x() : place.centroid.x())
      .BindDouble(9, has_extent ? place.extent.max().y() : place.centroid.y())
      .BindInt64(10, static_cast<int64_t>(place.keyframe_count));
  if (place.merged_into == 0) {
    upsert_place_.BindNull(11);
  } else {
    upsert_place_.BindUint64(11, place.merged_into);
  }
  upsert_place_.BindInt64(13, place.category_vectors).BindDouble(14, place.category_probability);
  if (Status s = upsert_place_.BindInt64(12, now_ns).Run(); !s.ok()) return s;
  if (Status s = clear_semantics_.BindText(1, map_id).BindUint64(2, place.id).Run(); !s.ok()) return s;
  for (int c = 0; c < core::kObjectClassCount; ++c) {
    if (place.object_counts[static_cast<size_t>(c)] == 0) continue;
    Status s = insert_semantics_.BindText(1, map_id)
                   .BindUint64(2, place.id)
                   .BindInt64(3, c)
                   .BindInt64(4, place.object_counts[static_cast<size_t>(c)])
                   .BindInt64(5, place.object_sightings[static_cast<size_t>(c)])
                   .Run();
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status PlaceGraphWriter::WriteEdge(const std::string& map_id, const core::PlaceEdge& edge) {
  return upsert_edge_.BindText(1, map_id)
      .BindUint64(2, edge.id)
      .BindUint64(3, edge.from)
      .BindUint64(4, edge.to)
      .BindText(5, EdgeKindText(edge.kind))
      .BindDouble(6, edge.length_m)
      .BindInt64(7, edge.traversals)
      .BindInt64(8, edge.blocked ? 1 : 0)
      .Run();
}

}  // namespace placegraph::storage::sqlite
