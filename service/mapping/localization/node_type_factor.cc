#include "service/mapping/localization/node_type_factor.h"

namespace placegraph::mapping::localization {

double NodeTypeFactor(core::JunctionType detected, core::JunctionType annotated) {
  using core::JunctionType;
  if (detected == annotated && annotated != JunctionType::kNone) return 1.0;
  if (detected == JunctionType::kEnd || annotated == JunctionType::kEnd) return 0.0;
  return 0.5;
}

}  // namespace placegraph::mapping::localization
