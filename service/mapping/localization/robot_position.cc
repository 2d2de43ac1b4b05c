#include "service/mapping/localization/robot_position.h"

#include <algorithm>

namespace placegraph::mapping::localization {

RobotPosition EstimateRobotPosition(const LocalizationMap& map, uint32_t last_edge, const ObservedSegment& last_segment) {
  const DirectedEdge& e = map.edges()[last_edge];
  RobotPosition p;
  p.edge_id = e.edge_id;
  p.along_m = last_segment.end_type == core::JunctionType::kNone ? std::clamp(last_segment.travelled_m, 0.0, e.length_m)
                                                                 : e.length_m;
  const MapJunction &a = map.junctions()[e.from], &b = map.junctions()[e.to];
  const double t = p.along_m / e.length_m;
  p.x = a.x + t * (b.x - a.x);
  p.y = a.y + t * (b.y - a.y);
  return p;
}

}  // namespace placegraph::mapping::localization
