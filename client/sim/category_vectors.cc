#include "client/sim/category_vectors.h"

#include <algorithm>
#include <cassert>
#include <numeric>

namespace placegraph::sim {

Status CategoryVectorOptions::Validate(size_t categories) const {
  if (categories < 2) return InvalidArgument("a classifier needs at least 2 categories");
  if (!(accuracy >= 0.0 && accuracy <= 1.0)) return InvalidArgument("accuracy must be in [0, 1]");
  if (!(peak > 1.0 / static_cast<double>(categories) && peak < 1.0)) {
    return InvalidArgument("peak must be in (1/categories, 1)");
  }
  if (!(noise >= 0.0 && noise < 1.0)) return InvalidArgument("noise must be in [0, 1)");
  return Status::Ok();
}

std::vector<double> DrawCategoryVector(size_t true_category, size_t categories, const CategoryVectorOptions& options,
                                       Rng& rng) {
  assert(options.Validate(categories).ok() && true_category < categories);
  size_t top = true_category;
  if (!rng.Bernoulli(options.accuracy)) {
    top = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(categories) - 2));
    if (top >= true_category) ++top;
  }
  const double rest = (1.0 - options.peak) / static_cast<double>(categories - 1);
  std::vector<double> v(categories);
  for (size_t c = 0; c < categories; ++c) {
    const double mean = c == top ? options.peak : rest;
    v[c] = mean * (1.0 + rng.Uniform(-options.noise, options.noise));
  }
  // Keep the drawn top category the largest entry: the frame is right exactly when top is true.
  const double others = *std::max_element(v.begin(), v.end());
  if (v[top] < others) std::swap(v[top], *std::max_element(v.begin(), v.end()));
  const double sum = std::accumulate(v.begin(), v.end(), 0.0);
  for (double& x : v) x /= sum;
  return v;
}

}  // namespace placegraph::sim
