// f_0 of topological-localization-edge-weights Eq. 2: how a detected junction type agrees with the
// map's. The path weight of Eq. 1 calls it for the first node reached.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_NODE_TYPE_FACTOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_NODE_TYPE_FACTOR_H_

#include "service/core/queries.h"

namespace placegraph::mapping::localization {

// Eq. 2: 1 when Td == Ta; 0.5 when they differ and neither is an End node; 0 when they differ and
// one is an End node (an End is the hardest type to get wrong). A map junction of type kNone
// agrees with nothing (and is no End node).
double NodeTypeFactor(core::JunctionType detected, core::JunctionType annotated);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_NODE_TYPE_FACTOR_H_
