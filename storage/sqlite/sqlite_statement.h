// A prepared SQLite statement: Bind*/Step/Column* helpers whose failures become Status.
// Prepared once by Database::Prepare and reused by the writer and the reader for every row.
#ifndef PLACEGRAPH_STORAGE_SQLITE_SQLITE_STATEMENT_H_
#define PLACEGRAPH_STORAGE_SQLITE_SQLITE_STATEMENT_H_

#include <cstdint>
#include <span>
#include <string_view>

#include "service/core/status.h"

struct sqlite3;
struct sqlite3_stmt;

namespace placegraph::storage::sqlite {

class Statement {
 public:
  Statement() = default;
  Statement(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  // Parameters are 1-based. Text and blobs are bound without a copy: the bytes must stay
  // valid until the next Step(). A bind failure is kept and returned by that Step().
  Statement& BindInt64(int index, int64_t value);
  Statement& BindUint64(int index, uint64_t value) {
    return BindInt64(index, static_cast<int64_t>(value));
  }
  Statement& BindDouble(int index, double value);
  Statement& BindText(int index, std::string_view text);
  Statement& BindBlob(int index, std::span<const uint8_t> bytes);  // empty binds a 0-byte blob
  Statement& BindNull(int index);

  // One step: true when a row is ready, false when the statement is done.
  Result<bool> Step();
  // Steps a statement run for its effect, then resets it.
  Status Run();
  // Ends the current use (releasing its read snapshot) and drops the bindings.
  void Reset();

  // Columns are 0-based and valid until the next Step() or Reset().
  int64_t ColumnInt64(int column) const;
  uint64_t ColumnUint64(int column) const { return static_cast<uint64_t>(ColumnInt64(column)); }
  double ColumnDouble(int column) const;
  bool ColumnIsNull(int column) const;
  std::string_view ColumnText(int column) const;
  std::span<const uint8_t> ColumnBlob(int column) const;

 private:
  void Keep(int rc, int index);

  sqlite3* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  Status bind_error_;
};

// Resets a statement when a read leaves its scope, so no read snapshot outlives the call
// (an open snapshot would stop WAL checkpoints).
class ResetOnExit {
 public:
  explicit ResetOnExit(Statement& statement) : statement_(statement) {}
  ~ResetOnExit() { statement_.Reset(); }
  ResetOnExit(const ResetOnExit&) = delete;
  ResetOnExit& operator=(const ResetOnExit&) = delete;

 private:
  Statement& statement_;
};

// Steps `statement` to the end, calling `on_row(statement)` (which returns a Status) per row;
// stops at the first failure.
template <typename OnRow>
Status ForEachRow(Statement& statement, OnRow&& on_row) {
  while (true) {
    Result<bool> row = statement.Step();
    if (!row.ok()) return row.status();
    if (!*row) return Status::Ok();
    if (Status status = on_row(statement); !status.ok()) return status;
  }
}

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_SQLITE_STATEMENT_H_
