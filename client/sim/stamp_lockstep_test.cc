#include "client/sim/stamp_lockstep.h"

#include <algorithm>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

// Three robots, one of them slow to start and one with far fewer samples: at every publish, no
// robot still publishing will next publish a sample more than the window older.
TEST(StampLockstep, NoRobotRunsMoreThanTheWindowAheadOfOneStillPublishing) {
  constexpr int64_t kWindow = 1000;
  const std::vector<std::vector<int64_t>> stamps = {
      [] { std::vector<int64_t> s; for (int64_t t = 0; t < 20000; t += 7) s.push_back(t); return s; }(),
      [] { std::vector<int64_t> s; for (int64_t t = 500; t < 20000; t += 13) s.push_back(t); return s; }(),
      {0, 100, 200, 3000},
  };
  StampLockstep lockstep(stamps.size(), kWindow);
  std::mutex mutex;
  std::vector<int64_t> next(stamps.size());
  for (size_t r = 0; r < stamps.size(); ++r) next[r] = stamps[r].front();
  std::vector<int64_t> published(stamps.size(), -1);
  std::vector<bool> done(stamps.size(), false);
  int64_t worst_lead = 0;
  std::vector<std::thread> threads;
  for (size_t r = 0; r < stamps.size(); ++r) {
    threads.emplace_back([&, r] {
      if (r == 1) std::this_thread::sleep_for(std::chrono::milliseconds(50));  // starts late
      for (int64_t t : stamps[r]) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          next[r] = t;
        }
        lockstep.WaitToPublish(r, t);
        std::lock_guard<std::mutex> lock(mutex);
        published[r] = t;
        for (size_t o = 0; o < stamps.size(); ++o) {
          if (o != r && !done[o]) worst_lead = std::max(worst_lead, t - next[o]);
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      done[r] = true;
      lockstep.Finish(r);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_LE(worst_lead, kWindow);
  EXPECT_GT(worst_lead, 0) << "robots do run ahead, up to the window";
  for (size_t r = 0; r < stamps.size(); ++r) EXPECT_EQ(published[r], stamps[r].back()) << "robot " << r << " published all";
}

}  // namespace
}  // namespace placegraph::sim
