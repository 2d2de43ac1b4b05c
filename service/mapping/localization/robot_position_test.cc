#include "service/mapping/localization/robot_position.h"

#include <gtest/gtest.h>

#include "service/mapping/localization/localization_map_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;

LocalizationMap OneCorridor() {
  fixture::Layer l;
  l.Junction(1, JunctionType::kT, 0, 0);
  l.Junction(2, JunctionType::kEnd, 0, 20);
  l.Edge(9, 1, 2);
  return l.Map();
}

TEST(EstimateRobotPosition, InsideTheEdgeIsTheDistanceTravelled) {
  const LocalizationMap map = OneCorridor();
  ObservedSegment s;
  s.kind = SegmentKind::kLastPartial;
  s.travelled_m = 5;
  const RobotPosition p = EstimateRobotPosition(map, 1, s);  // 2 -> 1
  EXPECT_EQ(p.edge_id, 9u);
  EXPECT_DOUBLE_EQ(p.along_m, 5);
  EXPECT_DOUBLE_EQ(p.x, 0);
  EXPECT_DOUBLE_EQ(p.y, 15);
}

TEST(EstimateRobotPosition, PastTheEndStaysAtTheEnd) {
  const LocalizationMap map = OneCorridor();
  ObservedSegment s;
  s.kind = SegmentKind::kLastPartial;
  s.travelled_m = 23;
  EXPECT_DOUBLE_EQ(EstimateRobotPosition(map, 0, s).along_m, 20);
}

TEST(EstimateRobotPosition, AtANodeIsTheEdgesEnd) {
  const LocalizationMap map = OneCorridor();
  ObservedSegment s;
  s.end_type = JunctionType::kEnd;
  s.travelled_m = 18;
  const RobotPosition p = EstimateRobotPosition(map, 0, s);
  EXPECT_DOUBLE_EQ(p.along_m, 20);
  EXPECT_DOUBLE_EQ(p.y, 20);
}

}  // namespace
}  // namespace placegraph::mapping::localization
