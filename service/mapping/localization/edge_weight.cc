#include "service/mapping/localization/edge_weight.h"

#include <cmath>

#include "service/mapping/localization/object_class_factor.h"

namespace placegraph::mapping::localization {

double ObjectProduct(const ObjectCorrespondence& correspondence, double gamma1, double f_i) {
  return ObjectClassFactor(correspondence.unmatched, f_i) * std::exp(-gamma1 * correspondence.sum_d_o);
}

double EdgeWeight(double f_j, double d_alpha_m, double object_product, double gamma2) {
  return f_j * std::exp(-gamma2 * d_alpha_m) + object_product;
}

}  // namespace placegraph::mapping::localization
