// Orders the store's commits against its consistent reads: a commit on any of the store's write
// connections waits while a consistent read runs, so reads on its several read connections see one state.
#ifndef PLACEGRAPH_STORAGE_SQLITE_COMMIT_GATE_H_
#define PLACEGRAPH_STORAGE_SQLITE_COMMIT_GATE_H_

#include <mutex>
#include <shared_mutex>

namespace placegraph::storage::sqlite {

class CommitGate {
 public:
  // Held by a connection's COMMIT only: the write lock and the batch's statements run outside it.
  std::unique_lock<std::shared_mutex> HoldForCommit() { return std::unique_lock<std::shared_mutex>(mutex_); }
  // Held for the whole of a consistent read; several readers at once.
  std::shared_lock<std::shared_mutex> HoldForReads() { return std::shared_lock<std::shared_mutex>(mutex_); }

 private:
  std::shared_mutex mutex_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_COMMIT_GATE_H_
