#include "service/core/edge_state.h"

#include <algorithm>
#include <cmath>

namespace placegraph::core {

int TraversalTimes::BinOf(double seconds) {
  if (!(seconds >= kFirstBinS)) return 0;
  const int b = 1 + static_cast<int>(std::floor(std::log2(seconds / kFirstBinS)));
  return std::min(b, kBins - 1);
}

void TraversalTimes::Add(double seconds) {
  seconds = std::max(0.0, seconds);
  min_s = count == 0 ? seconds : std::min(min_s, seconds);
  max_s = count == 0 ? seconds : std::max(max_s, seconds);
  ++count;
  sum_s += seconds;
  sum_sq_s += seconds * seconds;
  ++histogram[BinOf(seconds)];
}

void TraversalTimes::AddAll(const TraversalTimes& other) {
  if (other.count == 0) return;
  min_s = count == 0 ? other.min_s : std::min(min_s, other.min_s);
  max_s = count == 0 ? other.max_s : std::max(max_s, other.max_s);
  count += other.count;
  sum_s += other.sum_s;
  sum_sq_s += other.sum_sq_s;
  for (int b = 0; b < kBins; ++b) histogram[b] += other.histogram[b];
}

double TraversalTimes::StddevS() const {
  if (count < 2) return 0.0;
  const double mean = MeanS();
  return std::sqrt(std::max(0.0, sum_sq_s / static_cast<double>(count) - mean * mean));
}

double TraversalTimes::QuantileS(double q) const {
  if (count == 0) return 0.0;
  const double rank = std::clamp(q, 0.0, 1.0) * static_cast<double>(count);
  double below = 0;
  for (int b = 0; b < kBins; ++b) {
    if (histogram[b] == 0) continue;
    if (below + histogram[b] >= rank) {
      // The bin's range, narrowed to what was seen.
      const double lo = std::max(min_s, b == 0 ? 0.0 : kFirstBinS * std::ldexp(1.0, b - 1));
      const double hi = std::min(max_s, b == kBins - 1 ? max_s : kFirstBinS * std::ldexp(1.0, b));
      const double f = (rank - below) / histogram[b];
      return lo + f * std::max(0.0, hi - lo);
    }
    below += histogram[b];
  }
  return max_s;
}

}  // namespace placegraph::core
