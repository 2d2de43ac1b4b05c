#include "storage/sqlite/wal_checkpointer.h"

#include <utility>

#include "service/core/log.h"

namespace placegraph::storage::sqlite {

Result<std::unique_ptr<WalCheckpointer>> WalCheckpointer::Start(
    const std::string& path, int trigger_pages, std::chrono::milliseconds busy_timeout) {
  Result<std::unique_ptr<Database>> db = Database::Open(path, OpenMode::kReadWrite, busy_timeout);
  if (!db.ok()) return db.status();
  std::unique_ptr<WalCheckpointer> checkpointer(new WalCheckpointer(std::move(*db), trigger_pages));
  checkpointer->thread_ = std::thread([c = checkpointer.get()] { c->Run(); });
  return checkpointer;
}

WalCheckpointer::~WalCheckpointer() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wakeup_.notify_one();
  thread_.join();
}

void WalCheckpointer::Nudge(int wal_pages) {
  if (wal_pages < trigger_pages_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (requested_ > started_) return;  // a pass is already due
    ++requested_;
  }
  wakeup_.notify_one();
}

void WalCheckpointer::CheckpointAndWait() {
  std::unique_lock<std::mutex> lock(mutex_);
  const uint64_t request = ++requested_;
  wakeup_.notify_one();
  // A pass that started before this request may have missed the latest commit: wait for one
  // that covers it (or for the stop, which runs no further pass).
  pass_done_.wait(lock, [&] { return finished_ >= request || stop_; });
}

void WalCheckpointer::Run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wakeup_.wait(lock, [this] { return stop_ || requested_ > started_; });
    if (stop_) break;
    started_ = requested_;
    lock.unlock();
    // Busy means another connection is checkpointing; the next nudge tries again.
    if (Status s = db_->CheckpointPassive(); !s.ok() && s.code() != ErrorCode::kUnavailable) {
      PG_LOG(kWarning) << "storage: " << s.ToString();
    }
    lock.lock();
    finished_ = started_;
    pass_done_.notify_all();
  }
  pass_done_.notify_all();
}

}  // namespace placegraph::storage::sqlite
