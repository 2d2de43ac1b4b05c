// A map's prior junction layer (placegraph import-grid) in the prior_* tables, on its own
// connection: replaced in one transaction, read back whole. SqliteMapStore forwards to it.
#ifndef PLACEGRAPH_STORAGE_SQLITE_PRIOR_LAYER_STORE_H_
#define PLACEGRAPH_STORAGE_SQLITE_PRIOR_LAYER_STORE_H_

#include <memory>
#include <mutex>
#include <string>

#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class PriorLayerStore {
 public:
  // Takes the connection (read-write, or read-only for a read-only store); its file must be at
  // the latest schema version.
  static Result<std::unique_ptr<PriorLayerStore>> Create(std::unique_ptr<Database> db, bool read_only);

  // As MapStoreInterface::ReplacePriorLayer / LoadPriorLayer. Thread-safe.
  Status Replace(const std::string& map_id, const PriorLayer& layer);
  Result<PriorLayer> Load(const std::string& map_id);

  // Closes the connection; later calls return kUnavailable. Thread-safe, idempotent.
  void Close();

 private:
  PriorLayerStore(std::unique_ptr<Database> db, bool read_only) : db_(std::move(db)), read_only_(read_only) {}
  Status MapExists(const std::string& map_id);
  Status Write(const std::string& map_id, const PriorLayer& layer);

  std::mutex mutex_;
  std::unique_ptr<Database> db_;  // null once closed
  bool read_only_ = false;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_PRIOR_LAYER_STORE_H_
