#include "storage/sqlite/route_element_reader.h"

#include "service/core/junction_graph.h"

namespace placegraph::storage::sqlite {
namespace {

core::NodeKind NodeKindOf(std::string_view text) {
  return text == "JUNCTION" ? core::NodeKind::kJunction : core::NodeKind::kPlace;
}

}  // namespace

Result<std::unique_ptr<RouteElementReader>> RouteElementReader::Create(std::unique_ptr<Database> db) {
  std::unique_ptr<RouteElementReader> reader(new RouteElementReader(std::move(db)));
  if (Status s = reader->Prepare(); !s.ok()) return s;
  return reader;
}

Status RouteElementReader::Prepare() {
  return db_->PrepareEach({
      {&load_edge_,
       // Blocked as edge_states says (robots and people), the layer's own column otherwise.
       "SELECT e.from_kind, e.from_id, e.to_kind, e.to_id, e.length_m, e.traversals, coalesce(s.blocked, e.blocked) "
       "FROM edges e LEFT JOIN edge_states s ON s.map_id = e.map_id AND s.edge_id = e.edge_id "
       "WHERE e.map_id = ?1 AND e.edge_id = ?2"},
      {&load_junction_,
       "SELECT j.type, j.x, j.y, j.observations, coalesce(e.to_id, 0) FROM junctions j "
       "LEFT JOIN edges e ON e.map_id = j.map_id AND e.edge_id = ?3 + j.junction_id AND e.kind = 'MEMBERSHIP' "
       "WHERE j.map_id = ?1 AND j.junction_id = ?2"},
  });
}

Result<std::optional<StoredEdge>> RouteElementReader::LoadEdge(const std::string& map_id, uint64_t edge_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  ResetOnExit reset(load_edge_);
  Result<bool> row = load_edge_.BindText(1, map_id).BindUint64(2, edge_id).Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<StoredEdge>();
  StoredEdge e;
  e.id = edge_id;
  e.from_kind = NodeKindOf(load_edge_.ColumnText(0));
  e.from_id = load_edge_.ColumnUint64(1);
  e.to_kind = NodeKindOf(load_edge_.ColumnText(2));
  e.to_id = load_edge_.ColumnUint64(3);
  e.length_m = load_edge_.ColumnDouble(4);
  e.traversals = static_cast<uint32_t>(load_edge_.ColumnInt64(5));
  e.blocked = load_edge_.ColumnInt64(6) != 0;
  return std::optional(e);
}

Result<std::optional<core::JunctionInfo>> RouteElementReader::LoadJunction(const std::string& map_id,
                                                                           uint64_t junction_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  ResetOnExit reset(load_junction_);
  Result<bool> row =
      load_junction_.BindText(1, map_id).BindUint64(2, junction_id).BindUint64(3, core::kMembershipEdgeIdBase).Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<core::JunctionInfo>();
  core::JunctionInfo j;
  j.junction_id = junction_id;
  j.type = core::JunctionTypeFromName(load_junction_.ColumnText(0)).value_or(core::JunctionType::kNone);
  j.x = load_junction_.ColumnDouble(1);
  j.y = load_junction_.ColumnDouble(2);
  j.observations = static_cast<uint32_t>(load_junction_.ColumnInt64(3));
  j.place_id = load_junction_.ColumnUint64(4);
  return std::optional(j);
}

void RouteElementReader::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Statement* s : {&load_edge_, &load_junction_}) *s = Statement();
  db_.reset();
}

}  // namespace placegraph::storage::sqlite
