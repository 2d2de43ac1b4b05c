#include "service/mapping/localization/path_weight_missed_first_node.h"

#include <cmath>

namespace placegraph::mapping::localization {

double PathWeightMissedFirstNode(double f_0, double first_object_product, std::span<const double> edge_weights) {
  const double p = static_cast<double>(edge_weights.size() + 1);  // nodes α_1..α_P
  double w = (f_0 + first_object_product) / std::exp2(p);
  for (double e : edge_weights) w *= e;
  return w;
}

}  // namespace placegraph::mapping::localization
