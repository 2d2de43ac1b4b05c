// The store's schema as an ordered list of migrations, each applied in its own transaction and
// recorded in the `schema_version` table. SqliteMapStore migrates on open; tests stop earlier.
#ifndef PLACEGRAPH_STORAGE_SQLITE_SCHEMA_MIGRATIONS_H_
#define PLACEGRAPH_STORAGE_SQLITE_SCHEMA_MIGRATIONS_H_

#include <span>
#include <string_view>

#include "service/core/status.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

struct Migration {
  int version;                   // 1, 2, ...: position in the list
  std::string_view description;  // stored in schema_version
  const char* sql;               // constant DDL (and data moves), no values
};

// Ordered by version, starting at 1. Never edit a released entry: append a new one.
std::span<const Migration> Migrations();
int LatestSchemaVersion();

// The highest applied version; 0 for an empty file. kFailedPrecondition when the file holds
// tables but no schema_version (not a placegraph store).
Result<int> ReadSchemaVersion(Database& db);

// Applies, in order, every migration above the file's version up to `target_version`
// (LatestSchemaVersion() in production; an older one to build test files). Refuses with
// kFailedPrecondition a file whose version is newer than this build knows.
Status MigrateTo(Database& db, int target_version);

// For read-only opens, which cannot migrate: OK only when the file is at the latest version.
Status CheckSchemaIsLatest(Database& db);

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_SCHEMA_MIGRATIONS_H_
