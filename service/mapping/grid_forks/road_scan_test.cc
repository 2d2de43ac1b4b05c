#include "service/mapping/grid_forks/road_scan.h"

#include <numbers>

#include <gtest/gtest.h>

#include "service/mapping/grid_forks/test_grids.h"
#include "service/mapping/grid_forks/wall_clearance.h"

namespace placegraph::mapping::grid_forks {
namespace {

using testing::Carve;
using testing::WallGrid;

TEST(ScanRoads, TeeCentreSeesThreeRoadsOfTheCorridorsWidth) {
  FreeSpaceGrid grid = WallGrid(20, 12);
  Carve(grid, 1, 9.4, 19, 10.6);  // 1.2 m
  Carve(grid, 9.4, 1, 10.6, 10);
  const auto clearance = WallClearance(grid);
  const RoadScan scan = ScanRoads(grid, clearance, {10.0, 10.0}, GridForkOptions{});
  EXPECT_EQ(scan.type, core::JunctionType::kT);
  ASSERT_EQ(scan.roads.size(), 3u);
  for (const Road& r : scan.roads) {
    EXPECT_NEAR(r.width_m, 1.2, 0.15);
    EXPECT_GE(r.length_m, 1.0);
  }
}

TEST(ScanRoads, MiddleOfAStraightCorridorIsNoFork) {
  FreeSpaceGrid grid = WallGrid(20, 4);
  Carve(grid, 1, 1.2, 19, 2.8);
  const RoadScan scan = ScanRoads(grid, WallClearance(grid), {10.0, 2.0}, GridForkOptions{});
  EXPECT_EQ(scan.roads.size(), 2u);
  EXPECT_EQ(scan.type, core::JunctionType::kNone);
}

TEST(ScanRoads, NarrowSideRoadIsDropped) {
  FreeSpaceGrid grid = WallGrid(20, 12);
  Carve(grid, 1, 9.2, 19, 10.8);
  Carve(grid, 9.7, 1, 10.3, 10);  // 0.6 m: narrower than w_min
  const RoadScan scan = ScanRoads(grid, WallClearance(grid), {10.0, 10.0}, GridForkOptions{});
  EXPECT_EQ(scan.type, core::JunctionType::kNone);
}

TEST(TypeOfRoads, TwoRoadsAtRightAnglesAreAnL) {
  Road a, b;
  a.direction_rad = 0.0;
  b.direction_rad = std::numbers::pi / 2;
  EXPECT_EQ(TypeOfRoads({a, b}, 20.0), core::JunctionType::kL);
  b.direction_rad = std::numbers::pi - 0.2;  // 11° from opposite
  EXPECT_EQ(TypeOfRoads({a, b}, 20.0), core::JunctionType::kNone);
}

}  // namespace
}  // namespace placegraph::mapping::grid_forks
