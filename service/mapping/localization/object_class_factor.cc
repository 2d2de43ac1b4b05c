#include "service/mapping/localization/object_class_factor.h"


namespace placegraph::mapping::localization {

double ObjectClassFactor(uint32_t unmatched_objects, double f_i) {
  double factor = 1.0;  // a product, not std::pow: N_C is small and this is on the search's path
  for (uint32_t i = 0; i < unmatched_objects; ++i) factor *= f_i;
  return factor;
}

}  // namespace placegraph::mapping::localization
