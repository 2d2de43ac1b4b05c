// Turns an SQLite return code into the project's Status, with sqlite3_errmsg as the message.
// The only place that maps SQLite codes; the connection and statement wrappers call it.
#ifndef PLACEGRAPH_STORAGE_SQLITE_SQLITE_STATUS_H_
#define PLACEGRAPH_STORAGE_SQLITE_SQLITE_STATUS_H_

#include <string_view>

#include "service/core/status.h"

struct sqlite3;

namespace placegraph::storage::sqlite {

// OK for SQLITE_OK, SQLITE_ROW and SQLITE_DONE; otherwise "<what>: <errmsg>" with a code a
// caller can act on (busy -> kUnavailable, constraint -> kFailedPrecondition, ...).
// `db` may be null (open failures), then the generic text of `rc` is used.
Status SqliteStatus(sqlite3* db, int rc, std::string_view what);

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_SQLITE_STATUS_H_
