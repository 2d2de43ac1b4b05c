// The product of the f_i of topological-localization-edge-weights Eq. 5 over one edge's objects:
// 1 per object with a correspondence, f_i (0.8) per object without one, so f_i^N_C.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBJECT_CLASS_FACTOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBJECT_CLASS_FACTOR_H_

#include <cstdint>

namespace placegraph::mapping::localization {

// Eq. 5 multiplied over an edge: f_i^N_C, N_C the objects (annotated or detected) left without a
// correspondence.
double ObjectClassFactor(uint32_t unmatched_objects, double f_i);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBJECT_CLASS_FACTOR_H_
