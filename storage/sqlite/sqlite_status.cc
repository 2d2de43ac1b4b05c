#include "storage/sqlite/sqlite_status.h"

#include <sqlite3.h>

#include <string>

namespace placegraph::storage::sqlite {
namespace {

ErrorCode CodeFor(int rc) {
  switch (rc & 0xff) {  // primary code; extended codes only refine the message
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
    case SQLITE_FULL:
    case SQLITE_IOERR:
      return ErrorCode::kUnavailable;
    case SQLITE_CANTOPEN:
      return ErrorCode::kNotFound;
    case SQLITE_CONSTRAINT:
    case SQLITE_READONLY:
    case SQLITE_MISMATCH:
      return ErrorCode::kFailedPrecondition;
    case SQLITE_RANGE:
    case SQLITE_TOOBIG:
      return ErrorCode::kInvalidArgument;
    default:
      return ErrorCode::kInternal;
  }
}

}  // namespace

Status SqliteStatus(sqlite3* db, int rc, std::string_view what) {
  if (rc == SQLITE_OK || rc == SQLITE_ROW || rc == SQLITE_DONE) return Status::Ok();
  // errmsg describes the latest failure on the connection, which is this one: each
  // connection is used by one thread at a time.
  const char* detail = db != nullptr ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
  std::string message(what);
  message += ": ";
  message += detail;
  return Status(CodeFor(rc), std::move(message));
}

}  // namespace placegraph::storage::sqlite
