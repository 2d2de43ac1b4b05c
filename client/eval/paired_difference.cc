#include "client/eval/paired_difference.h"

#include <cassert>
#include <cmath>

namespace placegraph::eval {

PairedDifference Pair(std::span<const double> a, std::span<const double> b) {
  assert(a.size() == b.size());
  PairedDifference d;
  d.n = static_cast<int>(a.size());
  if (d.n == 0) return d;
  for (size_t i = 0; i < a.size(); ++i) {
    d.mean_a += a[i];
    d.mean_b += b[i];
  }
  d.mean_a /= d.n;
  d.mean_b /= d.n;
  for (size_t i = 0; i < a.size(); ++i) d.mean += a[i] - b[i];
  d.mean /= d.n;
  if (d.n < 2) return d;
  double squares = 0.0;
  for (size_t i = 0; i < a.size(); ++i) squares += std::pow(a[i] - b[i] - d.mean, 2);
  d.standard_error = std::sqrt(squares / (d.n - 1)) / std::sqrt(static_cast<double>(d.n));
  return d;
}

}  // namespace placegraph::eval
