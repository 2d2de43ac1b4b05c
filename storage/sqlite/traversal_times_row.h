// One row of edge_traversal_times (schema version 10): how it is written and read. The edge
// state store (imports, single adds) and the junction layer writer (in its transaction) share it.
#ifndef PLACEGRAPH_STORAGE_SQLITE_TRAVERSAL_TIMES_ROW_H_
#define PLACEGRAPH_STORAGE_SQLITE_TRAVERSAL_TIMES_ROW_H_

#include <string>

#include "service/core/edge_state.h"
#include "service/core/status.h"
#include "storage/sqlite/sqlite_statement.h"

namespace placegraph::storage::sqlite {

// Replaces the row of (map, edge): bound by RunUpsertTraversalTimes.
inline constexpr const char* kUpsertTraversalTimesSql =
    "INSERT OR REPLACE INTO edge_traversal_times (map_id, edge_id, count, sum_s, sum_sq_s, min_s, max_s, histogram) "
    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)";

// Binds `times` (its edge_id the row's) to a statement prepared from kUpsertTraversalTimesSql and runs it.
Status RunUpsertTraversalTimes(Statement& upsert, const std::string& map_id, const core::TraversalTimes& times);

// Reads columns count, sum_s, sum_sq_s, min_s, max_s, histogram from column `first` on.
void ReadTraversalTimes(const Statement& row, int first, core::TraversalTimes& times);

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_TRAVERSAL_TIMES_ROW_H_
