#include "client/sim/visibility.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

// Two 2 m x 2 m rooms side by side at 0.1 m per cell, split by a wall at column 20.
OccupancyGrid TwoRooms(bool door) {
  GridGeometry g;
  g.width = 41;
  g.height = 20;
  g.resolution = 0.1;
  OccupancyGrid grid(g, CellState::kFree);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const bool border = x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
      const bool opening = door && y >= 9 && y <= 11;
      if (border || (x == 20 && !opening)) grid.set({x, y}, CellState::kOccupied);
    }
  }
  return grid;
}

Landmark At(uint64_t id, const OccupancyGrid& grid, CellIndex cell, CellIndex anchor) {
  Landmark l;
  l.id = id;
  l.cell = cell;
  l.anchor = anchor;
  l.position = grid.CellToWorld(cell);
  return l;
}

TEST(VisibilityIndex, LandmarkBehindAWallIsNeverVisible) {
  const OccupancyGrid grid = TwoRooms(false);
  // 1: east face of the outer west wall; 2: west face of the middle wall (same room);
  // 3: east face of the middle wall (the other room); 4: the far room's east wall.
  const std::vector<Landmark> landmarks = {At(1, grid, {0, 10}, {1, 10}), At(2, grid, {20, 5}, {19, 5}),
                                           At(3, grid, {20, 5}, {21, 5}), At(4, grid, {40, 10}, {39, 10})};
  const VisibilityIndex index(grid, landmarks, VisibilityOptions{});
  for (int y = 1; y < 19; ++y) {
    for (int x = 1; x < 20; ++x) {
      const auto ids = index.Visible(grid.CellToWorld({x, y}));
      EXPECT_EQ(std::count(ids.begin(), ids.end(), 3), 0) << x << "," << y;
      EXPECT_EQ(std::count(ids.begin(), ids.end(), 4), 0) << x << "," << y;
    }
  }
  EXPECT_EQ(index.Visible(grid.CellToWorld({10, 10})), (std::vector<uint64_t>{1, 2}));
  EXPECT_EQ(index.Visible(grid.CellToWorld({30, 10})), (std::vector<uint64_t>{3, 4}));
}

TEST(VisibilityIndex, ADoorOpensTheLineOfSight) {
  const OccupancyGrid grid = TwoRooms(true);
  const std::vector<Landmark> landmarks = {At(1, grid, {40, 10}, {39, 10})};
  const VisibilityIndex index(grid, landmarks, VisibilityOptions{});
  EXPECT_EQ(index.Visible(grid.CellToWorld({5, 10})), (std::vector<uint64_t>{1}));
  EXPECT_TRUE(index.Visible(grid.CellToWorld({5, 2})).empty());  // the door is out of line
}

TEST(VisibilityIndex, RangeLimitsWhatIsSeen) {
  const OccupancyGrid grid = TwoRooms(false);
  const std::vector<Landmark> landmarks = {At(1, grid, {0, 10}, {1, 10})};
  VisibilityOptions options;
  options.max_range_m = 1.0;
  const VisibilityIndex index(grid, landmarks, options);
  EXPECT_EQ(index.Visible(grid.CellToWorld({9, 10})).size(), 1u);   // 0.9 m away
  EXPECT_TRUE(index.Visible(grid.CellToWorld({12, 10})).empty());  // 1.2 m away
}

TEST(PlaceLandmarks, DensityIdsAndDescriptorsAreStable) {
  const OccupancyGrid grid = TwoRooms(false);
  LandmarkOptions options;
  options.per_metre_of_wall = 2.0;
  const auto a = PlaceLandmarks(grid, options);
  const auto b = PlaceLandmarks(grid, options);
  // Wall faces: each room is 1.9 m x 1.8 m inside, so 2 * 2 * (1.9 + 1.8) m = 14.8 m.
  EXPECT_EQ(a.size(), 30u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, i + 1);
    EXPECT_EQ(grid.at(a[i].cell), CellState::kOccupied);
    EXPECT_EQ(grid.at(a[i].anchor), CellState::kFree);
    EXPECT_EQ(std::abs(a[i].cell.x - a[i].anchor.x) + std::abs(a[i].cell.y - a[i].anchor.y), 1);
    EXPECT_EQ(a[i].descriptor, b[i].descriptor);
    EXPECT_EQ(a[i].cell, b[i].cell);
  }
  EXPECT_NE(a[0].descriptor, a[1].descriptor);
  options.seed = 2;
  const auto c = PlaceLandmarks(grid, options);
  EXPECT_NE(a[0].descriptor, c[0].descriptor);
}

}  // namespace
}  // namespace placegraph::sim
