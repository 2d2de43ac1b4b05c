// Milliseconds on the steady clock since a start point: how every benchmark times one query.
#ifndef PLACEGRAPH_BENCH_COMMON_ELAPSED_H_
#define PLACEGRAPH_BENCH_COMMON_ELAPSED_H_

#include <chrono>

namespace placegraph::bench {

using Clock = std::chrono::steady_clock;

inline double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_COMMON_ELAPSED_H_
