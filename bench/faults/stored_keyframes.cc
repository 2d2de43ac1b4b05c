#include "bench/faults/stored_keyframes.h"

#include <sqlite3.h>

namespace placegraph::bench {

Result<StoredKeyframes> ReadStoredKeyframes(const std::string& db_path, const std::string& map_id) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::string message = db ? sqlite3_errmsg(db) : "out of memory";
    sqlite3_close(db);
    return Unavailable("cannot open " + db_path + ": " + message);
  }
  sqlite3_busy_timeout(db, 10000);
  StoredKeyframes stored;
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &stmt, nullptr) == SQLITE_OK &&
      sqlite3_step(stmt) == SQLITE_ROW) {
    stored.integrity = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
  } else {
    stored.integrity = std::string("not run: ") + sqlite3_errmsg(db);
  }
  sqlite3_finalize(stmt);
  stmt = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT robot_id, keyframe_id FROM keyframes WHERE map_id = ?", -1, &stmt, nullptr) !=
      SQLITE_OK) {
    std::string message = sqlite3_errmsg(db);
    sqlite3_close(db);
    return Unavailable("cannot read keyframes of " + db_path + ": " + message);
  }
  sqlite3_bind_text(stmt, 1, map_id.c_str(), -1, SQLITE_TRANSIENT);
  while (sqlite3_step(stmt) == SQLITE_ROW) {
    const std::string robot = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    ++stored.rows[robot];
    stored.ids[robot].insert(static_cast<uint64_t>(sqlite3_column_int64(stmt, 1)));
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return stored;
}

StoreCheck CheckStore(const StoredKeyframes& stored, const std::vector<RobotProgress>& progress) {
  StoreCheck check;
  for (const RobotProgress& p : progress) {
    const auto rows = stored.rows.find(p.robot_id);
    const auto ids = stored.ids.find(p.robot_id);
    const uint64_t distinct = ids == stored.ids.end() ? 0 : ids->second.size();
    check.stored += distinct;
    check.duplicates += (rows == stored.rows.end() ? 0 : rows->second) - distinct;
    for (uint64_t k = 1; k <= p.acked; ++k) {
      if (ids == stored.ids.end() || ids->second.count(k) == 0) ++check.acked_lost;
    }
    check.unacked += p.sent > p.acked ? p.sent - p.acked : 0;
  }
  return check;
}

}  // namespace placegraph::bench
