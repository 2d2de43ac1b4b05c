// A simulated scene classifier: per keyframe, a probability vector over the map's categories drawn
// around the room's true category, right (its largest entry on the true category) a given share of
// the frames. placegraph-eval categories feeds it to the place category filter.
#ifndef PLACEGRAPH_CLIENT_SIM_CATEGORY_VECTORS_H_
#define PLACEGRAPH_CLIENT_SIM_CATEGORY_VECTORS_H_

#include <cstddef>
#include <vector>

#include "client/sim/rng.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct CategoryVectorOptions {
  double accuracy = 0.6;  // share of frames whose largest entry is the true category
  double peak = 0.45;     // mean mass on the frame's top category (the rest spread with noise)
  double noise = 0.5;     // relative spread of every entry (uniform, ±noise of its mean)

  // Names the broken rule: accuracy in [0, 1], peak in (1/categories, 1), noise in [0, 1).
  Status Validate(size_t categories) const;
};

// One frame's vector: the top category is `true_category` with probability `accuracy`, else
// another drawn uniformly; it gets about `peak` of the mass, the others share the rest, every
// entry jittered, so the top one stays the largest. Sums to 1. Options must validate.
std::vector<double> DrawCategoryVector(size_t true_category, size_t categories, const CategoryVectorOptions& options,
                                       Rng& rng);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_CATEGORY_VECTORS_H_
