#include "client/sim/junction_truth.h"

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"
#include "client/sim/world.h"

namespace placegraph::sim {
namespace {

using core::JunctionType;

// A 30 m x 30 m block with 2 m wide corridors carved into it; every free cell is corridor 1
// unless below `room_below_y` (then room 2).
struct Corridors {
  explicit Corridors(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& boxes, double room_below_y = -1.0)
      : grid(testing::SolidGrid(30.0, 30.0, 0.05)) {
    for (const auto& [lo, hi] : boxes) testing::CarveFree(grid, lo, hi);
    labels = RoomLabelImage(grid.geometry());
    for (int y = 0; y < grid.height(); ++y) {
      for (int x = 0; x < grid.width(); ++x) {
        if (!grid.IsFree({x, y})) continue;
        labels.set({x, y}, grid.CellToWorld({x, y}).y() < room_below_y ? 2 : 1);
      }
    }
  }
  JunctionType At(double x, double y, uint32_t room = 1) const {
    return JunctionTruth(grid, labels, {1}, JunctionTruthOptions{}).At(room, {x, y});
  }
  OccupancyGrid grid;
  RoomLabelImage labels;
};

const std::pair<Eigen::Vector2d, Eigen::Vector2d> kHorizontal{{2.0, 14.0}, {28.0, 16.0}};
const std::pair<Eigen::Vector2d, Eigen::Vector2d> kDown{{14.0, 2.0}, {16.0, 16.0}};
const std::pair<Eigen::Vector2d, Eigen::Vector2d> kUp{{14.0, 14.0}, {16.0, 28.0}};

TEST(JunctionTruth, StraightCorridorIsNoJunctionEvenAlongTheWall) {
  const Corridors c({kHorizontal});
  EXPECT_EQ(c.At(15.0, 15.0), JunctionType::kNone);
  EXPECT_EQ(c.At(15.0, 14.3), JunctionType::kNone);
}

TEST(JunctionTruth, DeadEndIsAnEndNearItOnly) {
  const Corridors c({{{2.0, 14.0}, {15.0, 16.0}}});
  EXPECT_EQ(c.At(14.0, 15.0), JunctionType::kEnd);
  EXPECT_EQ(c.At(8.5, 15.0), JunctionType::kNone);
}

TEST(JunctionTruth, CornerIsAnLFromTheInnerWallToo) {
  const Corridors c({{{2.0, 14.0}, {16.0, 16.0}}, kDown});
  EXPECT_EQ(c.At(15.0, 15.0), JunctionType::kL);
  EXPECT_EQ(c.At(13.7, 14.3), JunctionType::kL);
}

TEST(JunctionTruth, ThreeOutletsAreATFourACross) {
  EXPECT_EQ(Corridors({kHorizontal, kDown}).At(15.0, 15.0), JunctionType::kT);
  EXPECT_EQ(Corridors({kHorizontal, kDown, kUp}).At(15.0, 15.0), JunctionType::kCross);
}

TEST(JunctionTruth, ADoorIntoARoomIsNoOutlet) {
  // A 1 m door below the corridor leads into room 2.
  const Corridors c({kHorizontal, {{14.5, 13.0}, {15.5, 14.0}}, {{10.0, 8.0}, {20.0, 13.0}}}, 14.0);
  EXPECT_EQ(c.At(15.0, 15.0), JunctionType::kNone);
  EXPECT_EQ(c.At(15.0, 10.0, 2), JunctionType::kNone);  // rooms have no junctions
}

TEST(JunctionTruth, ACorridorTheSegmentationCallsAnotherRoomIsStillAnOutlet) {
  // The corridor going down is room 2 below y = 14: a scanner sees a T all the same.
  EXPECT_EQ(Corridors({kHorizontal, kDown}, 14.0).At(15.0, 15.0), JunctionType::kT);
  // Without it the corridor goes straight on.
  EXPECT_EQ(Corridors({kHorizontal}, 14.0).At(15.0, 15.0), JunctionType::kNone);
}

TEST(JunctionTruth, ADoorAcrossTheCorridorDoesNotEndIt) {
  // A wall across the corridor at x = 18 with a 0.8 m open door, the door's cells in no room
  // (benchmark ground truth closes doors): the corridor carries on through it.
  Corridors c({kHorizontal});
  for (int y = 0; y < c.grid.height(); ++y) {
    for (int x = 0; x < c.grid.width(); ++x) {
      const Eigen::Vector2d p = c.grid.CellToWorld({x, y});
      if (p.x() < 18.0 || p.x() > 18.2 || p.y() < 14.0 || p.y() > 16.0) continue;
      const bool door = p.y() > 14.6 && p.y() < 15.4;
      c.grid.set({x, y}, door ? CellState::kFree : CellState::kOccupied);
      c.labels.set({x, y}, 0);
    }
  }
  EXPECT_EQ(c.At(16.0, 15.0), JunctionType::kNone);
  JunctionTruthOptions closed;
  closed.corridor_door_m = 0.0;  // the old reading: the door ends the corridor
  EXPECT_EQ(JunctionTruth(c.grid, c.labels, {1}, closed).At(1, {16.0, 15.0}), JunctionType::kEnd);
}

TEST(JunctionTruth, EveryGeneratedJunctionReadsAsItsType) {
  auto world = MakeGeneratedWorld(testing::SmallBuildingOptions(2), LandmarkOptions{});
  ASSERT_TRUE(world.ok());
  ASSERT_FALSE(world->junctions.empty());
  const JunctionTruth truth(world->grid, world->labels, {kCorridorLabel}, JunctionTruthOptions{});
  for (const GeneratedJunction& j : world->junctions) {
    EXPECT_EQ(truth.At(kCorridorLabel, j.position), j.type) << j.position.transpose();
  }
}

TEST(JunctionTruthOptions, ValidateNamesTheBrokenRule) {
  JunctionTruthOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.num_rays = 4;
  EXPECT_NE(o.Validate().message().find("num_rays"), std::string::npos);
  o = JunctionTruthOptions{};
  o.outlet_depth_factor = 0.5;
  EXPECT_NE(o.Validate().message().find("outlet_depth_factor"), std::string::npos);
  o = JunctionTruthOptions{};
  o.min_passage_width_m = -1.0;
  EXPECT_NE(o.Validate().message().find("min_passage_width_m"), std::string::npos);
  o = JunctionTruthOptions{};
  o.corridor_door_m = -0.1;
  EXPECT_NE(o.Validate().message().find("corridor_door_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
