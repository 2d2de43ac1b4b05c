// A place's category by recursive Bayesian filtering of a scene classifier's per-keyframe
// probability vectors (semantic-fork-topology, "Semantic mapping in a probabilistic manner"):
// a first-order Markov prior that mostly stays in the same category, optional category priors.
// The mapping worker keeps one per place; placegraph-eval categories compares it with per-frame
// maximum likelihood (the paper's Fig. 8).
#ifndef PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_FILTER_H_
#define PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_FILTER_H_

#include <cstddef>
#include <string>
#include <vector>

#include "service/core/map_categories.h"
#include "service/core/status.h"

namespace placegraph::mapping {

// The map's category list when it names none.
std::vector<std::string> DefaultPlaceCategories();

struct CategoryFilterOptions {
  // P(c_t = c_{t-1}): the first-order Markov prior's probability that consecutive keyframes of a
  // place show the same category; the rest moves to category c in proportion to π(c).
  double stay_probability = 0.9;
  // π(c), one per category of the map's list (the paper's Eq. 4 prior); empty: uniform. Need not
  // sum to 1 (normalised); every entry > 0.
  std::vector<double> category_prior;

  // Names the broken rule: stay in [0, 1); the prior empty or `categories` entries, finite, > 0.
  Status Validate(size_t categories) const;
};

// A classifier vector as a robot may send it: `categories` entries, finite, non-negative,
// summing to 1 within 1e-3. INVALID_ARGUMENT names the broken rule.
Status CheckCategoryVector(const std::vector<double>& probabilities, size_t categories);

// A map's category list as placegraph map create gives it: 1..64 names of 1..64 characters, each
// distinct, no comma or control character (a name is one field of a list); a prior empty or one
// finite value > 0 per name. INVALID_ARGUMENT names the broken rule.
Status CheckMapCategories(const core::MapCategories& categories);

// The names a map's vectors follow: its own list, or the default one when it names none.
std::vector<std::string> CategoryNamesOf(const core::MapCategories& categories);

class PlaceCategoryFilter {
 public:
  // Starts at the prior. Options must validate for `categories` (>= 1).
  PlaceCategoryFilter(size_t categories, const CategoryFilterOptions& options);

  // One keyframe's classifier vector (CheckCategoryVector holds), taken as the likelihood of
  // each category: predict with the Markov prior, multiply, normalise. A vector that would zero
  // every category (it contradicts the belief completely) restarts from the prior times it.
  void Update(const std::vector<double>& probabilities);

  const std::vector<double>& posterior() const { return posterior_; }
  // The maximum a posteriori category (ties: the lower index).
  size_t MapCategory() const;
  size_t updates() const { return updates_; }

 private:
  std::vector<double> prior_;  // π, normalised
  double stay_ = 0.9;
  std::vector<double> posterior_;
  size_t updates_ = 0;
};

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_PLACE_CATEGORY_FILTER_H_
