#include "service/mapping/place_category_filter.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace placegraph::mapping {
namespace {

constexpr double kSumTolerance = 1e-3;

void Normalise(std::vector<double>& v) {
  const double sum = std::accumulate(v.begin(), v.end(), 0.0);
  for (double& x : v) x /= sum;
}

}  // namespace

std::vector<std::string> DefaultPlaceCategories() { return core::DefaultPlaceCategories(); }

Status CheckMapCategories(const core::MapCategories& categories) {
  const std::vector<std::string>& names = categories.names;
  if (names.size() > core::kMaxCategories) {
    return InvalidArgument(std::to_string(names.size()) + " categories, more than " + std::to_string(core::kMaxCategories));
  }
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    if (name.empty() || name.size() > 64) return InvalidArgument("category name '" + name + "' is not 1..64 characters");
    for (const unsigned char c : name) {
      if (c == ',' || c < 0x20 || c == 0x7f) return InvalidArgument("category name '" + name + "' holds a comma or control character");
    }
    for (size_t j = 0; j < i; ++j) {
      if (names[j] == name) return InvalidArgument("category '" + name + "' is listed twice");
    }
  }
  CategoryFilterOptions options;
  options.category_prior = categories.prior;
  return options.Validate(CategoryNamesOf(categories).size());
}

std::vector<std::string> CategoryNamesOf(const core::MapCategories& categories) {
  return categories.names.empty() ? DefaultPlaceCategories() : categories.names;
}

Status CategoryFilterOptions::Validate(size_t categories) const {
  if (!(stay_probability >= 0.0 && stay_probability < 1.0)) return InvalidArgument("stay_probability must be in [0, 1)");
  if (!category_prior.empty() && category_prior.size() != categories) {
    return InvalidArgument("category_prior has " + std::to_string(category_prior.size()) + " entries, not one per category (" +
                           std::to_string(categories) + ")");
  }
  for (const double p : category_prior) {
    if (!std::isfinite(p) || !(p > 0.0)) return InvalidArgument("every category_prior entry must be finite and > 0");
  }
  return Status::Ok();
}

Status CheckCategoryVector(const std::vector<double>& probabilities, size_t categories) {
  if (probabilities.size() != categories) {
    return InvalidArgument("category vector has " + std::to_string(probabilities.size()) + " entries; the map has " +
                           std::to_string(categories) + " categories");
  }
  double sum = 0.0;
  for (const double p : probabilities) {
    if (!std::isfinite(p)) return InvalidArgument("category vector holds a value that is not finite");
    if (p < 0.0) return InvalidArgument("category vector holds a negative probability");
    sum += p;
  }
  if (std::abs(sum - 1.0) > kSumTolerance) {
    return InvalidArgument("category vector sums to " + std::to_string(sum) + ", not 1");
  }
  return Status::Ok();
}

PlaceCategoryFilter::PlaceCategoryFilter(size_t categories, const CategoryFilterOptions& options)
    : stay_(options.stay_probability) {
  assert(categories >= 1 && options.Validate(categories).ok());
  prior_ = options.category_prior.empty() ? std::vector<double>(categories, 1.0) : options.category_prior;
  Normalise(prior_);
  posterior_ = prior_;
}

void PlaceCategoryFilter::Update(const std::vector<double>& probabilities) {
  assert(probabilities.size() == posterior_.size());
  // Predict (Eq. 3, first-order Markov): stay with P = stay, else move to c in proportion to π(c).
  std::vector<double> belief(posterior_.size());
  for (size_t c = 0; c < belief.size(); ++c) belief[c] = stay_ * posterior_[c] + (1.0 - stay_) * prior_[c];
  // Correct with the frame's vector as the likelihood of each category.
  for (size_t c = 0; c < belief.size(); ++c) belief[c] *= probabilities[c];
  if (std::accumulate(belief.begin(), belief.end(), 0.0) <= 0.0) {
    for (size_t c = 0; c < belief.size(); ++c) belief[c] = prior_[c] * probabilities[c];
  }
  if (std::accumulate(belief.begin(), belief.end(), 0.0) <= 0.0) return;  // a vector zero on every category π allows
  Normalise(belief);
  posterior_ = std::move(belief);
  ++updates_;
}

size_t PlaceCategoryFilter::MapCategory() const {
  return static_cast<size_t>(std::max_element(posterior_.begin(), posterior_.end()) - posterior_.begin());
}

}  // namespace placegraph::mapping
