// A RAII SQLite connection opened with the store's PRAGMAs (WAL, synchronous=NORMAL, foreign
// keys, busy timeout), with constant-SQL execution and transactions. One per thread that uses it.
#ifndef PLACEGRAPH_STORAGE_SQLITE_SQLITE_DATABASE_H_
#define PLACEGRAPH_STORAGE_SQLITE_SQLITE_DATABASE_H_

#include <chrono>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "service/core/status.h"
#include "storage/sqlite/commit_gate.h"
#include "storage/sqlite/sqlite_statement.h"

struct sqlite3;

namespace placegraph::storage::sqlite {

enum class OpenMode {
  kReadWrite,  // creates the file when missing; the store's single writer
  kReadOnly,   // SQLITE_OPEN_READONLY; the file must exist
};

inline constexpr std::chrono::milliseconds kDefaultBusyTimeout{5000};

// Pages of new files. Keyframe rows are 2-8 KiB (landmark ids, descriptors): 16 KiB pages keep
// most of them off overflow chains, which measured 2-3x faster ingest than the 4 KiB default.
inline constexpr int kPageSizeBytes = 16384;

class Database {
 public:
  static Result<std::unique_ptr<Database>> Open(
      const std::string& path, OpenMode mode,
      std::chrono::milliseconds busy_timeout = kDefaultBusyTimeout);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs constant SQL (DDL, PRAGMAs, several statements allowed). Values never go through
  // here: they are bound to a prepared Statement.
  Status Execute(const char* sql);
  Result<Statement> Prepare(std::string_view sql);
  // Prepares each (statement, SQL) pair into its statement; the first failure is returned.
  Status PrepareEach(std::initializer_list<std::pair<Statement*, std::string_view>> statements);

  // BEGIN IMMEDIATE takes the write lock up front, so a busy file fails here (after the busy
  // timeout) and not halfway through a batch.
  Status BeginImmediate();
  // Waits for the commit gate, if one is set, while a consistent read of the store runs.
  Status Commit();
  // Safe to call when no transaction is open.
  void Rollback();
  // The gate this connection's commits pass (the store's; it outlives the connection).
  void SetCommitGate(CommitGate* gate) { commit_gate_ = gate; }

  // Rows changed by the latest INSERT, UPDATE or DELETE on this connection.
  int Changes() const;

  // Read-write connections do not checkpoint on commit (SQLite's default would stall the
  // committing thread on fsyncs); the store's WalCheckpointer does. WalPages() is the WAL's size
  // in pages after this connection's latest commit.
  int WalPages() const { return wal_pages_; }
  // A PASSIVE checkpoint: copies what it can without waiting for readers or writers.
  // kUnavailable when another checkpoint is running.
  Status CheckpointPassive();
  const std::string& path() const { return path_; }

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  Status ApplyPragmas(OpenMode mode);
  static int OnWalCommit(void* self, sqlite3* db, const char* name, int pages);

  sqlite3* db_;
  std::string path_;
  int wal_pages_ = 0;  // written by the hook, on the thread that commits
  CommitGate* commit_gate_ = nullptr;
};

// A read transaction on one connection for as long as it lives: the statements it spans read one
// state of the file (WAL snapshot isolation), however many commits land meanwhile.
class ReadTransaction {
 public:
  explicit ReadTransaction(Database& db) : db_(db), status_(db.Execute("BEGIN")) {}
  ~ReadTransaction() { db_.Rollback(); }
  ReadTransaction(const ReadTransaction&) = delete;
  ReadTransaction& operator=(const ReadTransaction&) = delete;
  const Status& status() const { return status_; }

 private:
  Database& db_;
  Status status_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_SQLITE_DATABASE_H_
