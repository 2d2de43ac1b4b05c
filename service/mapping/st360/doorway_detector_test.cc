#include "service/mapping/st360/doorway_detector.h"

#include <numbers>

#include <gtest/gtest.h>

#include "service/mapping/st360/test_scans.h"

namespace placegraph::mapping::st360 {
namespace {

using testing::Corridor;
using testing::RaycastScan;
using testing::Wall;
using testing::WallWithDoor;

bool Crosses(const std::vector<Wall>& walls, Eigen::Vector2d from, double yaw, Eigen::Vector2d to,
             const DoorwayOptions& options = {}) {
  return CrossesDoorway(ToScanPoints(RaycastScan("r", 1, from.x(), from.y(), yaw, walls)), to, options);
}

TEST(DoorwayDetector, AStepThroughADoorIntoARoomCrossesIt) {
  const auto walls = WallWithDoor(0.3, 0.9);
  EXPECT_TRUE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}));
  EXPECT_TRUE(Crosses(walls, {0, 0.2}, 0.0, {0.5, 0.1})) << "off the door's centre line";
}

TEST(DoorwayDetector, AStepShortOfTheDoorOrPastItDoesNot) {
  const auto walls = WallWithDoor(1.0, 0.9);
  EXPECT_FALSE(Crosses(walls, {0, 0}, 0.0, {0.5, 0})) << "the door lies beyond the step and its slack";
  EXPECT_FALSE(Crosses(walls, {0, 0}, 0.0, {0.02, 0})) << "turning on the spot crosses nothing";
}

TEST(DoorwayDetector, AStepSlantingThroughTheDoorCrossesIt) {
  const double yaw = std::numbers::pi / 5;  // 36° off the door's normal
  const Eigen::Vector2d from(0.3 - 0.3 * std::cos(yaw), -0.3 * std::sin(yaw));
  const Eigen::Vector2d to = from + 0.5 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  EXPECT_TRUE(Crosses(WallWithDoor(0.3, 1.0), from, yaw, to));
}

TEST(DoorwayDetector, AWideOpeningIsNoDoor) {
  EXPECT_FALSE(Crosses(WallWithDoor(0.3, 2.0), {0, 0}, 0.0, {0.5, 0}));
}

TEST(DoorwayDetector, ANarrowCorridorGoingOnIsNoDoor) {
  EXPECT_FALSE(Crosses(Corridor(-1.0, 10.0, 1.1), {0, 0}, 0.0, {0.5, 0}));
}

TEST(DoorwayDetector, ADoorInARoomsCornerCrossesIt) {
  // The room's wall runs on flush with the door's lower jamb: it opens on one side only.
  auto walls = WallWithDoor(0.3, 0.9);
  walls.push_back({{0.3, -0.45}, {3.0, -0.45}});
  EXPECT_TRUE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}));
  DoorwayOptions both_sides;
  both_sides.corner_doors = false;
  EXPECT_FALSE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}, both_sides)) << "the band past it is not clear";
}

TEST(DoorwayDetector, ANarrowCorridorPassingASideOpeningIsNoDoor) {
  // Its lower wall breaks off at x = 0.6 for a 1.3 m side opening, then comes back: one side opens
  // past the gap, as at a corner door, but the corridor goes on.
  const std::vector<Wall> walls = {{{0.3, 0.55}, {10.0, 0.55}},
                                   {{0.3, -0.55}, {0.6, -0.55}},
                                   {{1.9, -0.55}, {10.0, -0.55}}};
  EXPECT_FALSE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}));
  DoorwayOptions open_side_only;
  open_side_only.corridor_resume_m = 0.0;
  EXPECT_TRUE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}, open_side_only)) << "what the corner rule alone sees";
}

TEST(DoorwayDetector, ACorridorOpeningIntoARoomAlongItsWallCrossesIt) {
  // The room's upper wall runs on flush with the corridor's; the room opens below, and no wall
  // comes back on that side.
  std::vector<Wall> walls = {{{-3.0, 0.55}, {6.0, 0.55}}, {{-3.0, -0.55}, {0.3, -0.55}}, {{0.3, -0.55}, {0.3, -5.0}}};
  EXPECT_TRUE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}));
  walls.push_back({{0.3, -5.0}, {6.0, -5.0}});  // the room's far wall, well past the reach
  EXPECT_TRUE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}));
}

TEST(DoorwayDetector, ACorridorEndingInADoorIntoARoomCrossesIt) {
  auto walls = Corridor(-3.0, 0.3, 1.8);
  for (const Wall& w : WallWithDoor(0.3, 0.9)) walls.push_back(w);
  EXPECT_TRUE(Crosses(walls, {0, 0}, 0.0, {0.5, 0}));
}

TEST(DoorwayDetector, OptionsNameTheBrokenRule) {
  EXPECT_TRUE(DoorwayOptions{}.Validate().ok());
  DoorwayOptions o;
  o.max_width_m = 0;
  EXPECT_NE(o.Validate().message().find("max_width_m"), std::string::npos);
  o = {};
  o.open_to_m = 0.1;
  EXPECT_NE(o.Validate().message().find("open_to_m"), std::string::npos);
  o = {};
  o.jamb_inset_m = -0.1;
  EXPECT_NE(o.Validate().message().find("jamb_inset_m"), std::string::npos);
  o = {};
  o.corridor_resume_m = 0.5;  // within the band
  EXPECT_NE(o.Validate().message().find("corridor_resume_m"), std::string::npos);
  o = {};
  o.corridor_wall_m = -1;
  EXPECT_NE(o.Validate().message().find("corridor_wall_m"), std::string::npos);
  o = {};
  o.lookback_keyframes = 0;
  EXPECT_NE(o.Validate().message().find("lookback_keyframes"), std::string::npos);
  o = {};
  o.separating_crossings = -1;
  EXPECT_NE(o.Validate().message().find("separating_crossings"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::st360
