// The edge_states, edge_restrictions and edge_traversal_times tables (schema version 10) on their
// own connection: small point writes the daemon's edge handler makes. SqliteMapStore forwards.
#ifndef PLACEGRAPH_STORAGE_SQLITE_EDGE_STATE_STORE_H_
#define PLACEGRAPH_STORAGE_SQLITE_EDGE_STATE_STORE_H_

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "service/core/edge_state.h"
#include "service/core/status.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class EdgeStateStore {
 public:
  // Takes the connection (read-write, or read-only for a read-only store); its file must be at
  // the latest schema version.
  static Result<std::unique_ptr<EdgeStateStore>> Create(std::unique_ptr<Database> db, bool read_only);

  // As the MapStoreInterface methods of the same names. Thread-safe.
  Status SetState(const std::string& map_id, const core::EdgeState& state);
  Result<std::vector<core::EdgeState>> ListStates(const std::string& map_id);
  Status SetRestriction(const std::string& map_id, const core::EdgeRestriction& restriction);
  Status RemoveRestriction(const std::string& map_id, const std::string& robot_id, uint64_t edge_id);
  Result<std::vector<core::EdgeRestriction>> ListRestrictions(const std::string& map_id);
  Status AddTraversalTime(const std::string& map_id, uint64_t edge_id, double seconds);
  Status SetTraversalTimes(const std::string& map_id, const core::TraversalTimes& times);
  Result<std::vector<core::TraversalTimes>> ListTraversalTimes(const std::string& map_id);

  // Closes the connection; later calls return kUnavailable. Thread-safe, idempotent.
  void Close();

 private:
  EdgeStateStore(std::unique_ptr<Database> db, bool read_only) : db_(std::move(db)), read_only_(read_only) {}
  Status Writable() const;
  Status MapExists(const std::string& map_id);
  Result<core::TraversalTimes> LoadTimes(const std::string& map_id, uint64_t edge_id);
  Status StoreTimes(const std::string& map_id, const core::TraversalTimes& times);

  std::mutex mutex_;
  std::unique_ptr<Database> db_;  // null once closed
  bool read_only_ = false;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_EDGE_STATE_STORE_H_
