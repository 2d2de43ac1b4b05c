// Keeps robots that publish one run faster than real time in step on their own clocks: a robot
// runs at most `window_ns` of stamp ahead of the slowest robot still publishing, as robots
// driving at once would. Each robot publishes from its own thread; this only holds the fast ones.
#ifndef PLACEGRAPH_CLIENT_SIM_STAMP_LOCKSTEP_H_
#define PLACEGRAPH_CLIENT_SIM_STAMP_LOCKSTEP_H_

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

namespace placegraph::sim {

class StampLockstep {
 public:
  // `robots` >= 1 threads will call in; `window_ns` >= 0 (asserted).
  StampLockstep(size_t robots, int64_t window_ns);

  // Blocks robot `robot` until it may publish a sample of robot-clock time `stamp_ns` (its
  // stamps non-decreasing): until every other robot still publishing is at least that far on,
  // less the window. The slowest robot never waits, so the fleet always moves.
  void WaitToPublish(size_t robot, int64_t stamp_ns);
  // Robot `robot` has published everything (or failed): nobody waits for it any more.
  void Finish(size_t robot);

 private:
  bool MayGo(size_t robot, int64_t stamp_ns) const;

  static constexpr int64_t kFinished = std::numeric_limits<int64_t>::max();
  const int64_t window_ns_;
  std::mutex mutex_;
  std::condition_variable moved_;
  std::vector<int64_t> at_ns_;  // each robot's next stamp (minimum until it calls in), kFinished when done
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_STAMP_LOCKSTEP_H_
