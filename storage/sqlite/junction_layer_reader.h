// The junction layer's read query (`placegraph junctions`, render, the junction scorer) on its own
// read-only connection: in WAL mode it reads the last committed state and never waits for the writer.
#ifndef PLACEGRAPH_STORAGE_SQLITE_JUNCTION_LAYER_READER_H_
#define PLACEGRAPH_STORAGE_SQLITE_JUNCTION_LAYER_READER_H_

#include <memory>
#include <mutex>
#include <string>

#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class JunctionLayerReader {
 public:
  // Takes the (read-only) connection; its file must be at the latest schema version.
  static Result<std::unique_ptr<JunctionLayerReader>> Create(std::unique_ptr<Database> db);

  // As MapStoreInterface::ListJunctionLayer. Thread-safe: callers take turns on the connection.
  Result<StoredJunctionLayer> ListJunctionLayer(const std::string& map_id);

  // Closes the connection; later queries return kUnavailable. Thread-safe, idempotent.
  void Close();

 private:
  explicit JunctionLayerReader(std::unique_ptr<Database> db) : db_(std::move(db)) {}
  Status Prepare();

  std::mutex mutex_;
  std::unique_ptr<Database> db_;  // null once closed
  Statement map_exists_, list_junctions_, list_corridor_edges_, list_edge_objects_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_JUNCTION_LAYER_READER_H_
