// The bounded queue between the Enqueue* callers and the store's single writer thread. It cuts
// batches (size- or age-bounded) and numbers every item so Flush() can wait for what preceded it.
#ifndef PLACEGRAPH_STORAGE_SQLITE_SAMPLE_QUEUE_H_
#define PLACEGRAPH_STORAGE_SQLITE_SAMPLE_QUEUE_H_

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <variant>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/status.h"
#include "storage/map_store_interface.h"

namespace placegraph::storage::sqlite {

using Sample = std::variant<core::Keyframe, core::DetectionSet, core::Scan, core::LoopClosure,
                            PlaceGraphUpdate, core::CategoryVector>;

struct QueuedSample {
  Sample sample;
  uint64_t sequence = 0;  // 1, 2, ... in push order
  std::chrono::steady_clock::time_point enqueued;
};

class SampleQueue {
 public:
  SampleQueue(size_t max_samples, size_t max_batch, std::chrono::milliseconds max_delay);

  // Thread-safe; never blocks on the writer. kUnavailable when `max_samples` samples wait
  // already ("store queue full") or after Close().
  Status Push(Sample sample);

  // Writer thread: waits for the first item, then until `max_batch` items wait, the oldest has
  // waited `max_delay`, someone Flush()es or Close() is called; moves up to `max_batch` items
  // into *batch. False once closed and drained.
  bool PopBatch(std::vector<QueuedSample>* batch);

  // Writer thread: every item up to `sequence` is committed (or, when !status.ok(), failed).
  void MarkDone(uint64_t sequence, const Status& status);

  // Blocks until every item pushed before the call is done. Returns the first batch failure
  // since the previous WaitForPushed() (then forgets it), else OK.
  Status WaitForPushed();

  // Refuses further pushes; PopBatch() hands out what is left, then returns false.
  void Close();

 private:
  bool ShouldCutLocked() const;

  const size_t max_samples_;
  const size_t max_batch_;
  const std::chrono::milliseconds max_delay_;

  std::mutex mutex_;
  std::condition_variable writer_wakeup_;
  std::condition_variable done_;
  std::deque<QueuedSample> items_;
  uint64_t pushed_ = 0;        // sequence of the latest push
  uint64_t done_through_ = 0;  // sequence of the latest committed or failed item
  uint64_t awaited_ = 0;       // highest sequence someone blocks on
  Status unreported_failure_;
  bool closed_ = false;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_SAMPLE_QUEUE_H_
