#include "storage/sqlite/junction_layer_reader.h"

#include "service/core/junction_graph.h"

namespace placegraph::storage::sqlite {

Result<std::unique_ptr<JunctionLayerReader>> JunctionLayerReader::Create(std::unique_ptr<Database> db) {
  std::unique_ptr<JunctionLayerReader> reader(new JunctionLayerReader(std::move(db)));
  if (Status s = reader->Prepare(); !s.ok()) return s;
  return reader;
}

Status JunctionLayerReader::Prepare() {
  return db_->PrepareEach({
      {&map_exists_, "SELECT 1 FROM maps WHERE map_id = ?1"},
      // A junction's place is its membership edge's far end (edge id kMembershipEdgeIdBase + id).
      {&list_junctions_,
       "SELECT j.junction_id, j.type, j.x, j.y, j.observations, coalesce(e.to_id, 0) FROM junctions j "
       "LEFT JOIN edges e ON e.map_id = j.map_id AND e.edge_id = ?2 + j.junction_id AND e.kind = 'MEMBERSHIP' "
       "WHERE j.map_id = ?1 ORDER BY j.junction_id"},
      {&list_corridor_edges_,
       "SELECT edge_id, from_id, to_id, length_m, coalesce(heading_change, 0), traversals FROM edges "
       "WHERE map_id = ?1 AND from_kind = 'JUNCTION' AND to_kind = 'JUNCTION' ORDER BY edge_id"},
      {&list_edge_objects_,
       "SELECT object_id, edge_id, class_id, reference_node, d_n, d_e, visibility, observations, missed_passes "
       "FROM edge_objects WHERE map_id = ?1 ORDER BY object_id"},
  });
}

Result<StoredJunctionLayer> JunctionLayerReader::ListJunctionLayer(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  // Junctions, edges and objects of one commit: the mapping worker replaces the layer as a whole.
  ReadTransaction transaction(*db_);
  if (!transaction.status().ok()) return transaction.status();
  {
    ResetOnExit reset(map_exists_);
    Result<bool> row = map_exists_.BindText(1, map_id).Step();
    if (!row.ok()) return row.status();
    if (!*row) return NotFound("map '" + map_id + "' does not exist");
  }
  StoredJunctionLayer layer;
  {
    ResetOnExit reset(list_junctions_);
    list_junctions_.BindText(1, map_id).BindUint64(2, core::kMembershipEdgeIdBase);
    Status status = ForEachRow(list_junctions_, [&](Statement& row) {
      layer.junctions.push_back({row.ColumnUint64(0), core::JunctionTypeFromName(row.ColumnText(1)).value_or(core::JunctionType::kNone), row.ColumnDouble(2),
                                 row.ColumnDouble(3), static_cast<uint32_t>(row.ColumnInt64(4)),
                                 row.ColumnUint64(5)});
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  {
    ResetOnExit reset(list_corridor_edges_);
    list_corridor_edges_.BindText(1, map_id);
    Status status = ForEachRow(list_corridor_edges_, [&](Statement& row) {
      layer.edges.push_back({row.ColumnUint64(0), row.ColumnUint64(1), row.ColumnUint64(2), row.ColumnDouble(3),
                             row.ColumnDouble(4), static_cast<uint32_t>(row.ColumnInt64(5))});
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  ResetOnExit reset(list_edge_objects_);
  list_edge_objects_.BindText(1, map_id);
  Status status = ForEachRow(list_edge_objects_, [&](Statement& row) {
    layer.edge_objects.push_back({row.ColumnUint64(0), row.ColumnUint64(1), static_cast<uint16_t>(row.ColumnInt64(2)),
                                  row.ColumnUint64(3), row.ColumnDouble(4), row.ColumnDouble(5),
                                  static_cast<int8_t>(row.ColumnInt64(6)), static_cast<uint32_t>(row.ColumnInt64(7)),
                                  static_cast<uint32_t>(row.ColumnInt64(8))});
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return layer;
}

void JunctionLayerReader::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Statement* s : {&map_exists_, &list_junctions_, &list_corridor_edges_, &list_edge_objects_}) *s = Statement();
  db_.reset();
}

}  // namespace placegraph::storage::sqlite
