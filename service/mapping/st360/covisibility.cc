#include "service/mapping/st360/covisibility.h"

#include <algorithm>
#include <cassert>

namespace placegraph::mapping::st360 {
namespace {

// Eq. 1 from the counts of the two lists and of the ids they share.
double RatioOf(size_t common, size_t current, size_t reference) {
  const size_t only_current = current - common;
  const size_t only_reference = reference - common;
  const size_t all = common + only_reference + only_current;
  return all == 0 ? 0.0 : static_cast<double>(common) / static_cast<double>(all);
}

}  // namespace

double CalibratedCovisibility(double r_co, double same_spot_ratio) {
  assert(same_spot_ratio > 0.0);
  return std::min(1.0, r_co / same_spot_ratio);
}

double CovisibilityChangeProbability(double calibrated_r_co) { return 1.0 - calibrated_r_co; }

double CovisibilityRatio(std::span<const uint64_t> current, std::span<const uint64_t> reference) {
  assert(std::is_sorted(current.begin(), current.end()));
  assert(std::is_sorted(reference.begin(), reference.end()));
  size_t common = 0;
  auto a = current.begin();
  auto b = reference.begin();
  while (a != current.end() && b != reference.end()) {
    if (*a < *b) {
      ++a;
    } else if (*b < *a) {
      ++b;
    } else {
      ++common;
      ++a;
      ++b;
    }
  }
  return RatioOf(common, current.size(), reference.size());
}

double CovisibilityRatio(const LandmarkSet& current, const LandmarkSet& reference) {
  return RatioOf(LandmarkSet::CommonCount(current, reference), current.size(), reference.size());
}

std::vector<uint64_t> NormalizedLandmarkIds(std::vector<uint64_t> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace placegraph::mapping::st360
