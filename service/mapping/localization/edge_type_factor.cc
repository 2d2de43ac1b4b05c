#include "service/mapping/localization/edge_type_factor.h"

namespace placegraph::mapping::localization {

double EdgeTypeFactor(core::JunctionType detected_start, core::JunctionType annotated_start,
                      core::JunctionType detected_end, core::JunctionType annotated_end) {
  using core::JunctionType;
  const bool start_agrees = detected_start == annotated_start && annotated_start != JunctionType::kNone;
  const bool end_agrees = detected_end == JunctionType::kNone ||
                          (detected_end == annotated_end && annotated_end != JunctionType::kNone);
  if (start_agrees && end_agrees) return 1.0;
  if (!start_agrees && !end_agrees) return 0.125;
  return 0.35;
}

}  // namespace placegraph::mapping::localization
