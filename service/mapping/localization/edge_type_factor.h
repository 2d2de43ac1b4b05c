// f_j of topological-localization-edge-weights Eq. 4: how the detected types of an edge's two end
// nodes agree with the map's. The edge weight of each travelled edge uses it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_TYPE_FACTOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_TYPE_FACTOR_H_

#include "service/core/queries.h"

namespace placegraph::mapping::localization {

// Eq. 4: 1 when Td_j == Ta_j and Td_j+1 == Ta_j+1, 0.125 when both differ, 0.35 otherwise.
// A detected kNone at the end means the robot has not reached that node yet (it is inside the
// edge): an end not seen cannot disagree, so it counts as agreeing.
double EdgeTypeFactor(core::JunctionType detected_start, core::JunctionType annotated_start,
                      core::JunctionType detected_end, core::JunctionType annotated_end);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_TYPE_FACTOR_H_
