#include "storage/sqlite/edge_state_store.h"

#include "storage/sqlite/sqlite_statement.h"
#include "storage/sqlite/traversal_times_row.h"

namespace placegraph::storage::sqlite {

Result<std::unique_ptr<EdgeStateStore>> EdgeStateStore::Create(std::unique_ptr<Database> db, bool read_only) {
  return std::unique_ptr<EdgeStateStore>(new EdgeStateStore(std::move(db), read_only));
}

Status EdgeStateStore::Writable() const {
  if (!db_) return Unavailable("store is closed");
  if (read_only_) return FailedPrecondition("store is read-only");
  return Status::Ok();
}

Status EdgeStateStore::MapExists(const std::string& map_id) {
  Result<Statement> exists = db_->Prepare("SELECT 1 FROM maps WHERE map_id = ?1");
  if (!exists.ok()) return exists.status();
  Result<bool> row = exists->BindText(1, map_id).Step();
  if (!row.ok()) return row.status();
  if (!*row) return NotFound("map '" + map_id + "' does not exist");
  return Status::Ok();
}

Status EdgeStateStore::SetState(const std::string& map_id, const core::EdgeState& state) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = Writable(); !s.ok()) return s;
  if (Status s = MapExists(map_id); !s.ok()) return s;
  Result<Statement> upsert = db_->Prepare(
      "INSERT INTO edge_states (map_id, edge_id, blocked, reason, changed_by, changed_ns, traversals_at_change) "
      "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7) ON CONFLICT (map_id, edge_id) DO UPDATE SET "
      "blocked = excluded.blocked, reason = excluded.reason, changed_by = excluded.changed_by, "
      "changed_ns = excluded.changed_ns, traversals_at_change = excluded.traversals_at_change");
  if (!upsert.ok()) return upsert.status();
  return upsert->BindText(1, map_id)
      .BindUint64(2, state.edge_id)
      .BindInt64(3, state.blocked ? 1 : 0)
      .BindText(4, state.reason)
      .BindText(5, state.changed_by)
      .BindInt64(6, state.changed_ns)
      .BindInt64(7, state.traversals_at_change)
      .Run();
}

Result<std::vector<core::EdgeState>> EdgeStateStore::ListStates(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  if (Status s = MapExists(map_id); !s.ok()) return s;
  Result<Statement> rows = db_->Prepare(
      "SELECT edge_id, blocked, reason, changed_by, changed_ns, traversals_at_change FROM edge_states "
      "WHERE map_id = ?1 ORDER BY edge_id");
  if (!rows.ok()) return rows.status();
  rows->BindText(1, map_id);
  std::vector<core::EdgeState> out;
  Status s = ForEachRow(*rows, [&](Statement& r) {
    out.push_back({r.ColumnUint64(0), r.ColumnInt64(1) != 0, std::string(r.ColumnText(2)), std::string(r.ColumnText(3)),
                   r.ColumnInt64(4), static_cast<uint32_t>(r.ColumnInt64(5))});
    return Status::Ok();
  });
  if (!s.ok()) return s;
  return out;
}

Status EdgeStateStore::SetRestriction(const std::string& map_id, const core::EdgeRestriction& restriction) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = Writable(); !s.ok()) return s;
  if (Status s = MapExists(map_id); !s.ok()) return s;
  Result<Statement> upsert = db_->Prepare(
      "INSERT INTO edge_restrictions (map_id, robot_id, edge_id, reason, changed_ns) VALUES (?1, ?2, ?3, ?4, ?5) "
      "ON CONFLICT (map_id, robot_id, edge_id) DO UPDATE SET reason = excluded.reason, changed_ns = excluded.changed_ns");
  if (!upsert.ok()) return upsert.status();
  return upsert->BindText(1, map_id)
      .BindText(2, restriction.robot_id)
      .BindUint64(3, restriction.edge_id)
      .BindText(4, restriction.reason)
      .BindInt64(5, restriction.changed_ns)
      .Run();
}

Status EdgeStateStore::RemoveRestriction(const std::string& map_id, const std::string& robot_id, uint64_t edge_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = Writable(); !s.ok()) return s;
  if (Status s = MapExists(map_id); !s.ok()) return s;
  Result<Statement> remove =
      db_->Prepare("DELETE FROM edge_restrictions WHERE map_id = ?1 AND robot_id = ?2 AND edge_id = ?3");
  if (!remove.ok()) return remove.status();
  if (Status s = remove->BindText(1, map_id).BindText(2, robot_id).BindUint64(3, edge_id).Run(); !s.ok()) return s;
  if (db_->Changes() == 0) {
    return NotFound("robot '" + robot_id + "' has no restriction on edge " + std::to_string(edge_id));
  }
  return Status::Ok();
}

Result<std::vector<core::EdgeRestriction>> EdgeStateStore::ListRestrictions(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  if (Status s = MapExists(map_id); !s.ok()) return s;
  Result<Statement> rows = db_->Prepare(
      "SELECT edge_id, robot_id, reason, changed_ns FROM edge_restrictions WHERE map_id = ?1 ORDER BY robot_id, edge_id");
  if (!rows.ok()) return rows.status();
  rows->BindText(1, map_id);
  std::vector<core::EdgeRestriction> out;
  Status s = ForEachRow(*rows, [&](Statement& r) {
    out.push_back({r.ColumnUint64(0), std::string(r.ColumnText(1)), std::string(r.ColumnText(2)), r.ColumnInt64(3)});
    return Status::Ok();
  });
  if (!s.ok()) return s;
  return out;
}

Result<core::TraversalTimes> EdgeStateStore::LoadTimes(const std::string& map_id, uint64_t edge_id) {
  Result<Statement> row = db_->Prepare(
      "SELECT count, sum_s, sum_sq_s, min_s, max_s, histogram FROM edge_traversal_times "
      "WHERE map_id = ?1 AND edge_id = ?2");
  if (!row.ok()) return row.status();
  core::TraversalTimes t;
  t.edge_id = edge_id;
  Result<bool> found = row->BindText(1, map_id).BindUint64(2, edge_id).Step();
  if (!found.ok()) return found.status();
  if (*found) ReadTraversalTimes(*row, 0, t);
  return t;
}

Status EdgeStateStore::StoreTimes(const std::string& map_id, const core::TraversalTimes& t) {
  Result<Statement> upsert = db_->Prepare(kUpsertTraversalTimesSql);
  if (!upsert.ok()) return upsert.status();
  return RunUpsertTraversalTimes(*upsert, map_id, t);
}

Status EdgeStateStore::AddTraversalTime(const std::string& map_id, uint64_t edge_id, double seconds) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = Writable(); !s.ok()) return s;
  if (Status s = db_->BeginImmediate(); !s.ok()) return s;
  Status s = MapExists(map_id);
  Result<core::TraversalTimes> times = s.ok() ? LoadTimes(map_id, edge_id) : Result<core::TraversalTimes>(s);
  if (times.ok()) {
    times->Add(seconds);
    s = StoreTimes(map_id, *times);
  } else {
    s = times.status();
  }
  if (!s.ok()) {
    db_->Rollback();
    return s;
  }
  return db_->Commit();
}

Status EdgeStateStore::SetTraversalTimes(const std::string& map_id, const core::TraversalTimes& times) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = Writable(); !s.ok()) return s;
  if (Status s = MapExists(map_id); !s.ok()) return s;
  return StoreTimes(map_id, times);
}

Result<std::vector<core::TraversalTimes>> EdgeStateStore::ListTraversalTimes(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!db_) return Unavailable("store is closed");
  if (Status s = MapExists(map_id); !s.ok()) return s;
  Result<Statement> rows = db_->Prepare(
      "SELECT edge_id, count, sum_s, sum_sq_s, min_s, max_s, histogram FROM edge_traversal_times WHERE map_id = ?1 "
      "ORDER BY edge_id");
  if (!rows.ok()) return rows.status();
  rows->BindText(1, map_id);
  std::vector<core::TraversalTimes> out;
  Status s = ForEachRow(*rows, [&](Statement& r) {
    core::TraversalTimes t;
    t.edge_id = r.ColumnUint64(0);
    ReadTraversalTimes(r, 1, t);
    out.push_back(t);
    return Status::Ok();
  });
  if (!s.ok()) return s;
  return out;
}

void EdgeStateStore::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  db_.reset();
}

}  // namespace placegraph::storage::sqlite
