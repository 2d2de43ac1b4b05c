#include "storage/sqlite/sample_queue.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace placegraph::storage::sqlite {

SampleQueue::SampleQueue(size_t max_samples, size_t max_batch, std::chrono::milliseconds max_delay)
    : max_samples_(max_samples), max_batch_(max_batch), max_delay_(max_delay) {}

Status SampleQueue::Push(Sample sample) {
  const auto now = std::chrono::steady_clock::now();
  bool wake_writer = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closed_) return Unavailable("store is closed");
    if (items_.size() >= max_samples_) return Unavailable("store queue full");
    items_.push_back(QueuedSample{std::move(sample), ++pushed_, now});
    // Waking the writer for every sample would cost a context switch each; it only needs to
    // hear about the first item of a batch and a full batch.
    wake_writer = items_.size() == 1 || items_.size() == max_batch_;
  }
  if (wake_writer) writer_wakeup_.notify_one();
  return Status::Ok();
}

bool SampleQueue::ShouldCutLocked() const {
  return closed_ || items_.size() >= max_batch_ || awaited_ > done_through_;
}

bool SampleQueue::PopBatch(std::vector<QueuedSample>* batch) {
  std::unique_lock<std::mutex> lock(mutex_);
  writer_wakeup_.wait(lock, [this] { return closed_ || !items_.empty(); });
  if (items_.empty()) return false;  // closed and drained
  const auto deadline = items_.front().enqueued + max_delay_;
  writer_wakeup_.wait_until(lock, deadline, [this] { return ShouldCutLocked(); });
  const size_t count = std::min(items_.size(), max_batch_);
  const auto end = items_.begin() + static_cast<std::ptrdiff_t>(count);
  batch->insert(batch->end(), std::make_move_iterator(items_.begin()),
                std::make_move_iterator(end));
  items_.erase(items_.begin(), end);
  return true;
}

void SampleQueue::MarkDone(uint64_t sequence, const Status& status) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_through_ = sequence;
    if (!status.ok() && unreported_failure_.ok()) unreported_failure_ = status;
  }
  done_.notify_all();
}

Status SampleQueue::WaitForPushed() {
  bool wake_writer = false;
  std::unique_lock<std::mutex> lock(mutex_);
  const uint64_t target = pushed_;
  if (target > awaited_) {
    awaited_ = target;
    wake_writer = true;
  }
  if (wake_writer) writer_wakeup_.notify_one();
  done_.wait(lock, [this, target] { return done_through_ >= target; });
  return std::exchange(unreported_failure_, Status::Ok());
}

void SampleQueue::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  writer_wakeup_.notify_all();
}

}  // namespace placegraph::storage::sqlite
