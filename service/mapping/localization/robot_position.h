// Where the robot is now on a hypothesised path: the corridor edge it is on, how far along it,
// and that point in the map frame. LocalizePath fills each hypothesis with it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_ROBOT_POSITION_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_ROBOT_POSITION_H_

#include <cstdint>

#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/observed_path.h"

namespace placegraph::mapping::localization {

struct RobotPosition {
  uint64_t edge_id = 0;
  double along_m = 0;  // from the directed edge's start
  double x = 0, y = 0;
};

// On `last_edge`, travelled as `last_segment`: at its end when the segment ended at a node, else
// the distance travelled along it (at most the edge's length), on the chord between its junctions.
RobotPosition EstimateRobotPosition(const LocalizationMap& map, uint32_t last_edge, const ObservedSegment& last_segment);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_ROBOT_POSITION_H_
