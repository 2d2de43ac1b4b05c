// The SQLite store behind MapStoreInterface, as the daemon, the benchmarks and tests create it.
// Link placegraph_storage_sqlite; code that only uses a store links placegraph_storage_api.
#ifndef PLACEGRAPH_STORAGE_SQLITE_CREATE_SQLITE_MAP_STORE_H_
#define PLACEGRAPH_STORAGE_SQLITE_CREATE_SQLITE_MAP_STORE_H_

#include <memory>

#include "service/core/status.h"
#include "storage/map_store_interface.h"

namespace placegraph::storage {

// Opens (creating and migrating as needed) the SQLite store at options.path. INVALID_ARGUMENT
// for options that fail MapStoreOptions::Validate(), else the store's open and migration errors.
Result<std::unique_ptr<MapStoreInterface>> CreateSqliteMapStore(const MapStoreOptions& options);

}  // namespace placegraph::storage

#endif  // PLACEGRAPH_STORAGE_SQLITE_CREATE_SQLITE_MAP_STORE_H_
