// The median of a benchmark's rounds: one slow round on a noisy machine does not move it.
#ifndef PLACEGRAPH_BENCH_COMMON_MEDIAN_H_
#define PLACEGRAPH_BENCH_COMMON_MEDIAN_H_

#include <algorithm>
#include <vector>

namespace placegraph::bench {

// `v` must not be empty.
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_COMMON_MEDIAN_H_
