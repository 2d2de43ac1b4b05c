// The median of a benchmark's rounds (one slow round on a noisy machine does not move it), and
// percentiles of its round trips.
#ifndef PLACEGRAPH_BENCH_COMMON_MEDIAN_H_
#define PLACEGRAPH_BENCH_COMMON_MEDIAN_H_

#include <algorithm>
#include <cmath>
#include <vector>

namespace placegraph::bench {

// `v` must not be empty.
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2.0;
}

// The smallest value at or above fraction `p` of `v` (0.99: the p99); `v` must not be empty.
inline double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - 1)];
}

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_COMMON_MEDIAN_H_
