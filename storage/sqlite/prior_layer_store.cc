#include "storage/sqlite/prior_layer_store.h"

#include <chrono>

#include "service/core/junction_graph.h"
#include "storage/sqlite/sqlite_statement.h"

namespace placegraph::storage::sqlite {
namespace {

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Result<std::unique_ptr<PriorLayerStore>> PriorLayerStore::Create(std::unique_ptr<Database> db, bool read_only) {
  return std::unique_ptr<PriorLayerStore>(new PriorLayerStore(std::move(db), read_only));
}

Status PriorLayerStore::MapExists(const std::string& map_id) {
  Result<Statement> exists = db_->Prepare("SELECT 1 FROM maps WHERE map_id = ?1");
  if (!exists.ok()) return exists.status();
  Result<bool> row = exists->BindText(1, map_id).Step();
  if (!row.ok()) return row.status();
  if (!*row) return NotFound("map '" + map_id + "' does not exist");
  return Status::Ok();
}

Status PriorLayerStore::Write(const std::string& map_id, const PriorLayer& layer) {
  for (const char* table : {"prior_layers", "prior_junctions", "prior_corridors"}) {
    Result<Statement> clear = db_->Prepare(std::string("DELETE FROM ") + table + " WHERE map_id = ?1");
    if (!clear.ok()) return clear.status();
    if (Status s = clear->BindText(1, map_id).Run(); !s.ok()) return s;
  }
  if (layer.junctions.empty() && layer.corridors.empty()) return Status::Ok();
  Result<Statement> header = db_->Prepare("INSERT INTO prior_layers (map_id, source, imported_ns) VALUES (?1, ?2, ?3)");
  if (!header.ok()) return header.status();
  if (Status s = header->BindText(1, map_id).BindText(2, layer.source).BindInt64(3, NowNs()).Run(); !s.ok()) return s;
  Result<Statement> junction =
      db_->Prepare("INSERT INTO prior_junctions (map_id, junction_index, type, x, y) VALUES (?1, ?2, ?3, ?4, ?5)");
  if (!junction.ok()) return junction.status();
  for (size_t i = 0; i < layer.junctions.size(); ++i) {
    const core::PriorJunction& j = layer.junctions[i];
    ResetOnExit reset(*junction);
    Status s = junction->BindText(1, map_id)
                   .BindInt64(2, static_cast<int64_t>(i))
                   .BindText(3, core::JunctionTypeName(j.type))
                   .BindDouble(4, j.x)
                   .BindDouble(5, j.y)
                   .Run();
    if (!s.ok()) return s;
  }
  Result<Statement> corridor = db_->Prepare(
      "INSERT INTO prior_corridors (map_id, corridor_index, from_index, to_index, length_m, width_m) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  if (!corridor.ok()) return corridor.status();
  for (size_t i = 0; i < layer.corridors.size(); ++i) {
    const core::PriorCorridor& c = layer.corridors[i];
    ResetOnExit reset(*corridor);
    Status s = corridor->BindText(1, map_id)
                   .BindInt64(2, static_cast<int64_t>(i))
                   .BindInt64(3, c.from_index)
                   .BindInt64(4, c.to_index)
                   .BindDouble(5, c.length_m)
                   .BindDouble(6, c.width_m)
                   .Run();
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status PriorLayerStore::Replace(const std::string& map_id, const PriorLayer& layer) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  if (read_only_) return FailedPrecondition("store is read-only");
  if (Status s = db_->BeginImmediate(); !s.ok()) return s;
  Status s = MapExists(map_id);
  if (s.ok()) s = Write(map_id, layer);
  if (!s.ok()) {
    db_->Rollback();
    return s;
  }
  return db_->Commit();
}

Result<PriorLayer> PriorLayerStore::Load(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  if (Status s = MapExists(map_id); !s.ok()) return s;
  PriorLayer layer;
  Result<Statement> header = db_->Prepare("SELECT source FROM prior_layers WHERE map_id = ?1");
  if (!header.ok()) return header.status();
  Result<bool> row = header->BindText(1, map_id).Step();
  if (!row.ok()) return row.status();
  if (*row) layer.source = std::string(header->ColumnText(0));
  Result<Statement> junctions =
      db_->Prepare("SELECT type, x, y FROM prior_junctions WHERE map_id = ?1 ORDER BY junction_index");
  if (!junctions.ok()) return junctions.status();
  junctions->BindText(1, map_id);
  Status s = ForEachRow(*junctions, [&](Statement& r) {
    layer.junctions.push_back({core::JunctionTypeFromName(r.ColumnText(0)).value_or(core::JunctionType::kNone),
                               r.ColumnDouble(1), r.ColumnDouble(2)});
    return Status::Ok();
  });
  if (!s.ok()) return s;
  Result<Statement> corridors = db_->Prepare(
      "SELECT from_index, to_index, length_m, width_m FROM prior_corridors WHERE map_id = ?1 ORDER BY corridor_index");
  if (!corridors.ok()) return corridors.status();
  corridors->BindText(1, map_id);
  s = ForEachRow(*corridors, [&](Statement& r) {
    layer.corridors.push_back({static_cast<uint32_t>(r.ColumnInt64(0)), static_cast<uint32_t>(r.ColumnInt64(1)),
                               r.ColumnDouble(2), r.ColumnDouble(3)});
    return Status::Ok();
  });
  if (!s.ok()) return s;
  return layer;
}

void PriorLayerStore::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  db_.reset();
}

}  // namespace placegraph::storage::sqlite
