#include "storage/sqlite/sqlite_database.h"

#include <sqlite3.h>

#include <string>
#include <utility>

#include "storage/sqlite/sqlite_status.h"

namespace placegraph::storage::sqlite {

Result<std::unique_ptr<Database>> Database::Open(const std::string& path, OpenMode mode,
                                                 std::chrono::milliseconds busy_timeout) {
  // NOMUTEX: each connection is used by one thread at a time (the writer thread, or the
  // reader under its mutex), so SQLite's own per-call locking would only cost time.
  const int flags = SQLITE_OPEN_NOMUTEX |
                    (mode == OpenMode::kReadOnly ? SQLITE_OPEN_READONLY
                                                 : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  sqlite3* handle = nullptr;
  const int rc = sqlite3_open_v2(path.c_str(), &handle, flags, nullptr);
  // sqlite3_open_v2 hands back a handle even on failure; the destructor closes it.
  std::unique_ptr<Database> db(new Database(handle, path));
  const char* how = mode == OpenMode::kReadOnly ? "read-only" : "read-write";
  if (rc != SQLITE_OK) {
    return SqliteStatus(handle, rc, "cannot open store '" + path + "' " + how);
  }
  sqlite3_busy_timeout(handle, static_cast<int>(busy_timeout.count()));
  if (Status status = db->ApplyPragmas(mode); !status.ok()) {
    return Status(status.code(), "store '" + path + "': " + status.message());
  }
  return db;
}

Database::~Database() { sqlite3_close_v2(db_); }

Status Database::ApplyPragmas(OpenMode mode) {
  if (Status s = Execute("PRAGMA foreign_keys = ON"); !s.ok()) return s;
  if (mode == OpenMode::kReadOnly) return Status::Ok();  // journal mode is the writer's choice
  // Only takes effect on a new, empty file: it has to come before WAL mode is switched on.
  if (Status s = Execute("PRAGMA page_size = 16384"); !s.ok()) return s;
  static_assert(kPageSizeBytes == 16384, "keep the PRAGMA above in step");
  Result<Statement> journal = Prepare("PRAGMA journal_mode = WAL");
  if (!journal.ok()) return journal.status();
  Result<bool> row = journal->Step();
  if (!row.ok()) return row.status();
  if (!*row || journal->ColumnText(0) != "wal") {
    return FailedPrecondition("cannot switch to WAL journal mode (got '" +
                              std::string(*row ? journal->ColumnText(0) : "") + "')");
  }
  // NORMAL in WAL mode: a commit survives a process crash; only an OS crash or power loss
  // can drop the latest transactions, never corrupt the file.
  if (Status s = Execute("PRAGMA synchronous = NORMAL"); !s.ok()) return s;
  // After a checkpoint resets the WAL, its file shrinks back to this size (64 MiB).
  if (Status s = Execute("PRAGMA journal_size_limit = 67108864"); !s.ok()) return s;
  sqlite3_wal_hook(db_, &Database::OnWalCommit, this);  // replaces the auto-checkpoint
  return Status::Ok();
}

int Database::OnWalCommit(void* self, sqlite3* /*db*/, const char* /*name*/, int pages) {
  static_cast<Database*>(self)->wal_pages_ = pages;
  return SQLITE_OK;
}

Status Database::CheckpointPassive() {
  const int rc =
      sqlite3_wal_checkpoint_v2(db_, nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
  if (rc == SQLITE_OK) return Status::Ok();
  return SqliteStatus(db_, rc, "checkpointing the WAL of '" + path_ + "'");
}

Status Database::Execute(const char* sql) {
  char* error = nullptr;
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &error);
  sqlite3_free(error);  // the same text as sqlite3_errmsg, which SqliteStatus reads
  if (rc == SQLITE_OK) return Status::Ok();
  return SqliteStatus(db_, rc, std::string("running '") + sql + "'");
}

Result<Statement> Database::Prepare(std::string_view sql) {
  sqlite3_stmt* stmt = nullptr;
  const int rc = sqlite3_prepare_v3(db_, sql.data(), static_cast<int>(sql.size()),
                                    SQLITE_PREPARE_PERSISTENT, &stmt, nullptr);
  if (rc != SQLITE_OK) {
    sqlite3_finalize(stmt);
    return SqliteStatus(db_, rc, "preparing '" + std::string(sql) + "'");
  }
  return Statement(db_, stmt);
}

Status Database::PrepareEach(std::initializer_list<std::pair<Statement*, std::string_view>> statements) {
  for (const auto& [statement, sql] : statements) {
    Result<Statement> prepared = Prepare(sql);
    if (!prepared.ok()) return prepared.status();
    *statement = std::move(*prepared);
  }
  return Status::Ok();
}

Status Database::BeginImmediate() { return Execute("BEGIN IMMEDIATE"); }

Status Database::Commit() {
  std::unique_lock<std::shared_mutex> hold;
  if (commit_gate_ != nullptr) hold = commit_gate_->HoldForCommit();
  return Execute("COMMIT");
}

void Database::Rollback() {
  if (sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
}

int Database::Changes() const { return sqlite3_changes(db_); }

}  // namespace placegraph::storage::sqlite
