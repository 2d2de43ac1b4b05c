#include "service/mapping/localization/path_weight_detected_first_node.h"

#include <cmath>

namespace placegraph::mapping::localization {

double PathWeightDetectedFirstNode(std::span<const double> edge_weights) {
  double w = 1.0 / std::exp2(static_cast<double>(edge_weights.size()));
  for (double e : edge_weights) w *= e;
  return w;
}

}  // namespace placegraph::mapping::localization
