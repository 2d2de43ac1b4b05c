#include "client/replay/scan_occupancy.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::replay {
namespace {

// A 360-beam scan from (x, y) inside the square room [0, 4] x [0, 4]; beams in `open` (a
// doorway in the east wall, 1.5 <= y <= 2.5) read no return.
core::Scan RoomScan(double x, double y) {
  core::Scan scan;
  scan.pose = core::Pose::Planar(x, y, 0.0);
  scan.angle_min_rad = static_cast<float>(-std::numbers::pi);
  scan.angle_increment_rad = static_cast<float>(std::numbers::pi / 180.0);
  scan.range_max_m = 80.f;
  for (int b = 0; b < 360; ++b) {
    const double a = scan.angle_min_rad + b * scan.angle_increment_rad;
    const double c = std::cos(a), s = std::sin(a);
    const double tx = c > 1e-9 ? (4.0 - x) / c : c < -1e-9 ? -x / c : 1e9;
    const double ty = s > 1e-9 ? (4.0 - y) / s : s < -1e-9 ? -y / s : 1e9;
    const double t = std::min(tx, ty);
    const double hit_y = y + t * s;
    const bool doorway = tx <= ty && c > 0 && hit_y > 1.5 && hit_y < 2.5;
    scan.ranges_m.push_back(doorway ? 81.83f : static_cast<float>(t));
    scan.qualities.push_back(doorway ? 0.f : 100.f);
  }
  return scan;
}

TEST(OccupancyFromScans, WallsAreOccupiedTheRoomFreeAndTheDoorwayOpen) {
  const core::Scan a = RoomScan(1.0, 1.0), b = RoomScan(3.0, 3.0), c = RoomScan(2.0, 2.0);
  ScanOccupancyOptions options;
  options.max_ray_m = 6.0;
  options.trace_no_return = true;
  Result<sim::OccupancyGrid> grid = OccupancyFromScans({&a, &b, &c}, options);
  ASSERT_TRUE(grid.ok()) << grid.status().ToString();
  auto state = [&](double x, double y) { return grid->at(grid->WorldToCell({x, y})); };
  EXPECT_EQ(state(2.0, 2.0), sim::CellState::kFree);
  EXPECT_EQ(state(0.5, 3.5), sim::CellState::kFree);
  // A wall on a cell border is drawn in the cell on either side of it.
  auto wall = [&](double x, double y, double dx, double dy) {
    return state(x - dx, y - dy) == sim::CellState::kOccupied || state(x + dx, y + dy) == sim::CellState::kOccupied;
  };
  EXPECT_TRUE(wall(2.0, 4.0, 0.0, 0.02));  // north wall
  EXPECT_TRUE(wall(0.0, 1.0, 0.02, 0.0));  // west wall
  EXPECT_TRUE(wall(4.0, 1.0, 0.02, 0.0));  // east wall beside the doorway
  EXPECT_EQ(state(4.5, 2.0), sim::CellState::kFree);              // through the doorway
  EXPECT_EQ(state(2.0, 4.6), sim::CellState::kUnknown);           // behind a wall
}

TEST(OccupancyFromScans, NoReturnBeamsAreSkippedUnlessTraced) {
  const core::Scan a = RoomScan(2.0, 2.0);
  Result<sim::OccupancyGrid> grid = OccupancyFromScans({&a}, ScanOccupancyOptions{});
  ASSERT_TRUE(grid.ok());
  // Beyond the doorway nothing was seen; the grid ends a margin past the walls.
  EXPECT_EQ(grid->at(grid->WorldToCell({4.5, 2.0})), sim::CellState::kUnknown);
  EXPECT_EQ(grid->at(grid->WorldToCell({2.0, 2.0})), sim::CellState::kFree);
}

TEST(OccupancyFromScans, NoScansOrBadOptionsAreRefused) {
  EXPECT_FALSE(OccupancyFromScans({}, {}).ok());
  const core::Scan a = RoomScan(1.0, 1.0);
  ScanOccupancyOptions bad;
  bad.occupied_ratio = 0.0;
  const Result<sim::OccupancyGrid> refused = OccupancyFromScans({&a}, bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("occupied_ratio"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::replay
