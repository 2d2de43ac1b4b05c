#include "storage/sqlite/junction_layer_writer.h"

#include "service/core/junction_graph.h"
#include "storage/sqlite/traversal_times_row.h"

namespace placegraph::storage::sqlite {

Result<std::unique_ptr<JunctionLayerWriter>> JunctionLayerWriter::Create(Database* db) {
  std::unique_ptr<JunctionLayerWriter> writer(new JunctionLayerWriter(db));
  if (Status s = writer->Prepare(); !s.ok()) return s;
  return writer;
}

Status JunctionLayerWriter::Prepare() {
  return db_->PrepareEach({
      {&upsert_junction_,
       "INSERT INTO junctions (map_id, junction_id, type, x, y, observations) VALUES (?1, ?2, ?3, ?4, ?5, ?6) "
       "ON CONFLICT (map_id, junction_id) DO UPDATE SET type = excluded.type, x = excluded.x, y = excluded.y, "
       "observations = excluded.observations"},
      {&delete_junction_, "DELETE FROM junctions WHERE map_id = ?1 AND junction_id = ?2"},
      {&upsert_membership_,
       "INSERT INTO edges (map_id, edge_id, from_kind, from_id, to_kind, to_id, kind) "
       "VALUES (?1, ?2, 'JUNCTION', ?3, 'PLACE', ?4, 'MEMBERSHIP') "
       "ON CONFLICT (map_id, edge_id) DO UPDATE SET to_id = excluded.to_id"},
      {&delete_membership_, "DELETE FROM edges WHERE map_id = ?1 AND edge_id = ?2"},
      {&upsert_corridor_,
       "INSERT INTO edges (map_id, edge_id, from_kind, from_id, to_kind, to_id, kind, length_m, traversals, "
       "heading_change) VALUES (?1, ?2, 'JUNCTION', ?3, 'JUNCTION', ?4, 'TRAVERSED', ?5, ?6, ?7) "
       "ON CONFLICT (map_id, edge_id) DO UPDATE SET from_id = excluded.from_id, to_id = excluded.to_id, "
       "length_m = excluded.length_m, traversals = excluded.traversals, heading_change = excluded.heading_change"},
      {&delete_edge_, "DELETE FROM edges WHERE map_id = ?1 AND edge_id = ?2"},
      {&clear_junctions_, "DELETE FROM junctions WHERE map_id = ?1"},
      // An object id names one object whichever edge holds it: it may move to another edge.
      {&delete_edge_object_, "DELETE FROM edge_objects WHERE map_id = ?1 AND object_id = ?2"},
      {&insert_edge_object_,
       "INSERT INTO edge_objects (map_id, edge_id, object_id, class_id, reference_node, d_n, d_e, visibility, "
       "observations, missed_passes) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)"},
      // Every edge with a junction end: corridor and membership edges, none of the place layer's.
      {&clear_junction_edges_,
       "DELETE FROM edges WHERE map_id = ?1 AND (from_kind = 'JUNCTION' OR to_kind = 'JUNCTION')"},
      // The junction layer times its corridor edges: their rows are its to replace.
      {&upsert_times_, kUpsertTraversalTimesSql},
      {&delete_times_, "DELETE FROM edge_traversal_times WHERE map_id = ?1 AND edge_id = ?2"},
      {&clear_corridor_times_,
       "DELETE FROM edge_traversal_times WHERE map_id = ?1 AND edge_id >= ?2 AND edge_id < ?3"},
  });
}

Status JunctionLayerWriter::Write(const std::string& map_id, const JunctionLayerUpdate& update) {
  if (update.replaces_layer) {
    for (Statement* clear : {&clear_junction_edges_, &clear_junctions_}) {
      if (Status s = clear->BindText(1, map_id).Run(); !s.ok()) return s;
    }
    Status s = clear_corridor_times_.BindText(1, map_id)
                   .BindUint64(2, core::kCorridorEdgeIdBase)
                   .BindUint64(3, core::kMembershipEdgeIdBase)
                   .Run();
    if (!s.ok()) return s;
  }
  for (uint64_t id : update.removed_edges) {
    if (Status s = delete_edge_.BindText(1, map_id).BindUint64(2, id).Run(); !s.ok()) return s;
    if (Status s = delete_times_.BindText(1, map_id).BindUint64(2, id).Run(); !s.ok()) return s;
  }
  for (uint64_t id : update.removed_junctions) {
    if (Status s = delete_junction_.BindText(1, map_id).BindUint64(2, id).Run(); !s.ok()) return s;
    Status s = delete_membership_.BindText(1, map_id).BindUint64(2, core::kMembershipEdgeIdBase + id).Run();
    if (!s.ok()) return s;
  }
  for (const core::JunctionInfo& junction : update.junctions) {
    if (Status s = WriteJunction(map_id, junction); !s.ok()) return s;
  }
  for (const core::CorridorEdgeInfo& edge : update.edges) {
    Status s = upsert_corridor_.BindText(1, map_id)
                   .BindUint64(2, edge.edge_id)
                   .BindUint64(3, edge.from_id)
                   .BindUint64(4, edge.to_id)
                   .BindDouble(5, edge.length_m)
                   .BindInt64(6, edge.traversals)
                   .BindDouble(7, edge.heading_change_rad)
                   .Run();
    if (!s.ok()) return s;
  }
  for (const core::TraversalTimes& times : update.traversal_times) {
    if (Status s = RunUpsertTraversalTimes(upsert_times_, map_id, times); !s.ok()) return s;
  }
  // After the edges: an object's edge must be stored (the foreign key), and a removed edge took its own.
  for (uint64_t id : update.removed_edge_objects) {
    if (Status s = delete_edge_object_.BindText(1, map_id).BindUint64(2, id).Run(); !s.ok()) return s;
  }
  for (const core::EdgeObject& object : update.edge_objects) {
    if (Status s = WriteEdgeObject(map_id, object); !s.ok()) return s;
  }
  return Status::Ok();
}

Status JunctionLayerWriter::WriteEdgeObject(const std::string& map_id, const core::EdgeObject& object) {
  if (Status s = delete_edge_object_.BindText(1, map_id).BindUint64(2, object.object_id).Run(); !s.ok()) return s;
  return insert_edge_object_.BindText(1, map_id)
      .BindUint64(2, object.edge_id)
      .BindUint64(3, object.object_id)
      .BindInt64(4, object.class_id)
      .BindUint64(5, object.reference_junction)
      .BindDouble(6, object.d_n_m)
      .BindDouble(7, object.d_e_m)
      .BindInt64(8, object.visibility)
      .BindInt64(9, object.observations)
      .BindInt64(10, object.missed_passes)
      .Run();
}

Status JunctionLayerWriter::WriteJunction(const std::string& map_id, const core::JunctionInfo& junction) {
  Status s = upsert_junction_.BindText(1, map_id)
                 .BindUint64(2, junction.junction_id)
                 .BindText(3, core::JunctionTypeName(junction.type))  // NONE fails the CHECK: never stored
                 .BindDouble(4, junction.x)
                 .BindDouble(5, junction.y)
                 .BindInt64(6, junction.observations)
                 .Run();
  if (!s.ok()) return s;
  const uint64_t membership = core::kMembershipEdgeIdBase + junction.junction_id;
  if (junction.place_id == 0) return delete_membership_.BindText(1, map_id).BindUint64(2, membership).Run();
  return upsert_membership_.BindText(1, map_id)
      .BindUint64(2, membership)
      .BindUint64(3, junction.junction_id)
      .BindUint64(4, junction.place_id)
      .Run();
}

}  // namespace placegraph::storage::sqlite
