// Point reads of single edges and junctions for the daemon's route graph, which applies each map
// event as it comes, on its own read-only connection (WAL: the last committed state, no waiting).
#ifndef PLACEGRAPH_STORAGE_SQLITE_ROUTE_ELEMENT_READER_H_
#define PLACEGRAPH_STORAGE_SQLITE_ROUTE_ELEMENT_READER_H_

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class RouteElementReader {
 public:
  // Takes the (read-only) connection; its file must be at the latest schema version.
  static Result<std::unique_ptr<RouteElementReader>> Create(std::unique_ptr<Database> db);

  // As MapStoreInterface::LoadEdge and LoadJunction. Thread-safe: callers take turns.
  Result<std::optional<StoredEdge>> LoadEdge(const std::string& map_id, uint64_t edge_id);
  Result<std::optional<core::JunctionInfo>> LoadJunction(const std::string& map_id, uint64_t junction_id);

  // Closes the connection; later reads return kUnavailable. Thread-safe, idempotent.
  void Close();

 private:
  explicit RouteElementReader(std::unique_ptr<Database> db) : db_(std::move(db)) {}
  Status Prepare();

  std::mutex mutex_;
  std::unique_ptr<Database> db_;  // null once closed
  Statement load_edge_, load_junction_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_ROUTE_ELEMENT_READER_H_
