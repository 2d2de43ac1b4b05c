// Copies the WAL back into the database file on its own thread and connection, so the store's
// writer never stalls on a checkpoint's fsyncs. SqliteMapStore's writer nudges it after commits.
#ifndef PLACEGRAPH_STORAGE_SQLITE_WAL_CHECKPOINTER_H_
#define PLACEGRAPH_STORAGE_SQLITE_WAL_CHECKPOINTER_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "service/core/status.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class WalCheckpointer {
 public:
  // Checkpoints once the WAL holds `trigger_pages`; the file must exist (in WAL mode).
  static Result<std::unique_ptr<WalCheckpointer>> Start(const std::string& path, int trigger_pages,
                                                        std::chrono::milliseconds busy_timeout);
  ~WalCheckpointer();  // finishes the running pass, stops the thread
  WalCheckpointer(const WalCheckpointer&) = delete;
  WalCheckpointer& operator=(const WalCheckpointer&) = delete;

  // After a commit that left `wal_pages` in the WAL: starts a pass when past the trigger.
  // Cheap; never waits.
  void Nudge(int wal_pages);
  // Runs a pass now and waits for it: the writer's brake when the WAL outgrows its limit
  // because it writes faster than passes complete.
  void CheckpointAndWait();

 private:
  WalCheckpointer(std::unique_ptr<Database> db, int trigger_pages)
      : db_(std::move(db)), trigger_pages_(trigger_pages) {}
  void Run();

  std::unique_ptr<Database> db_;  // the checkpoint thread's alone
  const int trigger_pages_;

  std::mutex mutex_;
  std::condition_variable wakeup_;
  std::condition_variable pass_done_;
  uint64_t requested_ = 0;  // passes asked for
  uint64_t started_ = 0;    // the request count when the latest pass started
  uint64_t finished_ = 0;   // the request count the latest finished pass covered
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_WAL_CHECKPOINTER_H_
