#include "service/mapping/localization/object_correspondence.h"

#include <algorithm>
#include <cmath>

namespace placegraph::mapping::localization {
namespace {

// One class's objects: the annotated ones in the window (shifted) and the detected ones.
void MatchClass(std::span<const double> a, std::span<const double> b, const CorrespondenceParams& p, bool with_pairs,
                ObjectCorrespondence& out) {
  const size_t m = a.size(), n = b.size();
  if (m == 0 || n == 0) {
    out.unmatched += static_cast<uint32_t>(m + n);
    return;
  }
  const double alone = std::log(1.0 / p.f_i);  // cost of an object without a pair
  // cost[i][j]: best cost of the first i annotated and first j detected objects.
  thread_local std::vector<double> cost;
  cost.assign((m + 1) * (n + 1), 0.0);
  auto at = [n](size_t i, size_t j) { return i * (n + 1) + j; };
  for (size_t i = 0; i <= m; ++i) cost[at(i, 0)] = alone * i;
  for (size_t j = 0; j <= n; ++j) cost[at(0, j)] = alone * j;
  for (size_t i = 1; i <= m; ++i) {
    for (size_t j = 1; j <= n; ++j) {
      double best = std::min(cost[at(i - 1, j)], cost[at(i, j - 1)]) + alone;
      const double d = std::abs(a[i - 1] - b[j - 1]);
      if (d <= p.gate_m) best = std::min(best, cost[at(i - 1, j - 1)] + p.gamma1 * d);
      cost[at(i, j)] = best;
    }
  }
  // Walk back the same choices to count (and list) the pairs.
  size_t i = m, j = n;
  const size_t first_pair = out.d_o.size();
  while (i > 0 && j > 0) {
    const double d = std::abs(a[i - 1] - b[j - 1]);
    if (d <= p.gate_m && cost[at(i, j)] == cost[at(i - 1, j - 1)] + p.gamma1 * d) {
      out.sum_d_o += d;
      if (with_pairs) out.d_o.push_back(d);
      --i, --j;
    } else if (cost[at(i, j)] == cost[at(i - 1, j)] + alone) {
      ++out.unmatched, --i;
    } else {
      ++out.unmatched, --j;
    }
  }
  out.unmatched += static_cast<uint32_t>(i + j);
  if (with_pairs) std::reverse(out.d_o.begin() + first_pair, out.d_o.end());
}

// Calls visit(annotated run, detected run) for each class either side has, in class order.
template <typename Visit>
void ForEachClass(std::span<const PlacedObject> annotated, std::span<const PlacedObject> detected, Visit visit) {
  size_t ia = 0, ib = 0;
  while (ia < annotated.size() || ib < detected.size()) {
    const uint16_t c = ia == annotated.size()  ? detected[ib].class_id
                       : ib == detected.size() ? annotated[ia].class_id
                                               : std::min(annotated[ia].class_id, detected[ib].class_id);
    const size_t a0 = ia, b0 = ib;
    while (ia < annotated.size() && annotated[ia].class_id == c) ++ia;
    while (ib < detected.size() && detected[ib].class_id == c) ++ib;
    visit(annotated.subspan(a0, ia - a0), detected.subspan(b0, ib - b0));
  }
}

bool InWindow(const PlacedObject& o, const CorrespondenceParams& p) {
  return o.d_n_m >= p.window_lo_m && o.d_n_m <= p.window_hi_m;
}

}  // namespace

void SortForCorrespondence(std::vector<PlacedObject>& objects) {
  std::sort(objects.begin(), objects.end(), [](const PlacedObject& x, const PlacedObject& y) {
    return x.class_id != y.class_id ? x.class_id < y.class_id : x.d_n_m < y.d_n_m;
  });
}

ObjectCorrespondence FindCorrespondence(std::span<const PlacedObject> annotated, std::span<const PlacedObject> detected,
                                        const CorrespondenceParams& params, bool with_pairs) {
  ObjectCorrespondence out;
  thread_local std::vector<double> a, b;
  ForEachClass(annotated, detected, [&](std::span<const PlacedObject> in_map, std::span<const PlacedObject> seen) {
    a.clear();
    b.clear();
    for (const PlacedObject& o : in_map) {
      if (InWindow(o, params)) a.push_back(o.d_n_m - params.annotated_shift_m);
    }
    for (const PlacedObject& o : seen) b.push_back(o.d_n_m);
    MatchClass(a, b, params, with_pairs, out);
  });
  return out;
}

uint32_t MinimumUnmatched(std::span<const PlacedObject> annotated, std::span<const PlacedObject> detected,
                          const CorrespondenceParams& params) {
  uint32_t unmatched = 0;
  ForEachClass(annotated, detected, [&](std::span<const PlacedObject> in_map, std::span<const PlacedObject> seen) {
    int64_t balance = -static_cast<int64_t>(seen.size());
    for (const PlacedObject& o : in_map) balance += InWindow(o, params);
    unmatched += static_cast<uint32_t>(balance < 0 ? -balance : balance);
  });
  return unmatched;
}

}  // namespace placegraph::mapping::localization
