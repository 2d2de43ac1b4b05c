#include "service/mapping/localization/object_class_factor.h"

#include <cmath>

namespace placegraph::mapping::localization {

double ObjectClassFactor(uint32_t unmatched_objects, double f_i) {
  return std::pow(f_i, static_cast<double>(unmatched_objects));
}

}  // namespace placegraph::mapping::localization
