#include "service/mapping/st360/weighted_hamming_distance.h"

namespace placegraph::mapping::st360 {

double WeightedHammingDistance(const ClassCounts& current, const ClassCounts& reference, double th) {
  const double denominator = static_cast<double>(current.total()) + static_cast<double>(reference.total());
  if (denominator == 0.0) return 0.0;
  // Classes absent from both have w_c = 0, so walking the union of the sparse entries is Eq. 3
  // over all 80 classes.
  double distance = 0.0;
  const auto& a = current.entries();
  const auto& b = reference.entries();
  size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    uint32_t n_cur = 0, n_ref = 0;
    if (j == b.size() || (i < a.size() && a[i].class_id < b[j].class_id)) {
      n_cur = a[i++].count;
    } else if (i == a.size() || b[j].class_id < a[i].class_id) {
      n_ref = b[j++].count;
    } else {
      n_cur = a[i++].count;
      n_ref = b[j++].count;
    }
    const bool same_side = (n_ref - th) * (n_cur - th) > 0.0;
    if (!same_side) distance += (n_cur + n_ref) / denominator;
  }
  return distance;
}

}  // namespace placegraph::mapping::st360
