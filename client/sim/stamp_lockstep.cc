#include "client/sim/stamp_lockstep.h"

#include <cassert>

namespace placegraph::sim {

StampLockstep::StampLockstep(size_t robots, int64_t window_ns)
    : window_ns_(window_ns), at_ns_(robots, std::numeric_limits<int64_t>::min()) {
  assert(robots >= 1 && window_ns >= 0);
}

bool StampLockstep::MayGo(size_t robot, int64_t stamp_ns) const {
  for (size_t other = 0; other < at_ns_.size(); ++other) {
    if (other == robot || at_ns_[other] == kFinished) continue;
    // A robot not started yet (minimum) holds everyone: nobody runs ahead of its first sample.
    if (at_ns_[other] == std::numeric_limits<int64_t>::min() || stamp_ns - window_ns_ > at_ns_[other]) return false;
  }
  return true;
}

void StampLockstep::WaitToPublish(size_t robot, int64_t stamp_ns) {
  assert(robot < at_ns_.size());
  std::unique_lock<std::mutex> lock(mutex_);
  at_ns_[robot] = stamp_ns;
  moved_.notify_all();
  moved_.wait(lock, [&] { return MayGo(robot, stamp_ns); });
}

void StampLockstep::Finish(size_t robot) {
  assert(robot < at_ns_.size());
  std::lock_guard<std::mutex> lock(mutex_);
  at_ns_[robot] = kFinished;
  moved_.notify_all();
}

}  // namespace placegraph::sim
