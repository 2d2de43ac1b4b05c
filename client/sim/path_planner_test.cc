#include "client/sim/path_planner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "client/sim/building_generator.h"
#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

// A 10 m x 6 m room at 0.05 m with a wall across x = 5 m and a gap of `gap_m` at its top.
OccupancyGrid RoomWithWall(double gap_m) {
  GridGeometry g;
  g.width = 200;
  g.height = 120;
  g.resolution = 0.05;
  OccupancyGrid grid(g, CellState::kFree);
  const int gap_cells = static_cast<int>(std::lround(gap_m / g.resolution));
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const bool border = x == 0 || y == 0 || x == g.width - 1 || y == g.height - 1;
      const bool wall = (x == 99 || x == 100) && y < g.height - 1 - gap_cells;
      if (border || wall) grid.set({x, y}, CellState::kOccupied);
    }
  }
  return grid;
}

// The smallest distance from any point of the path (sampled every 1 cm) to an occupied cell's square.
double Clearance(const OccupancyGrid& grid, const std::vector<Eigen::Vector2d>& path) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1] - path[i]).norm();
    const int samples = std::max(1, static_cast<int>(length / 0.01));
    for (int s = 0; s <= samples; ++s) {
      const Eigen::Vector2d p = path[i] + (path[i + 1] - path[i]) * (static_cast<double>(s) / samples);
      const CellIndex c = grid.WorldToCell(p);
      for (int dy = -12; dy <= 12; ++dy) {
        for (int dx = -12; dx <= 12; ++dx) {
          const CellIndex n{c.x + dx, c.y + dy};
          if (!grid.Contains(n) || grid.at(n) != CellState::kOccupied) continue;
          const Eigen::Vector2d lo = grid.origin() + grid.resolution() * Eigen::Vector2d(n.x, n.y);
          const Eigen::Vector2d nearest = p.cwiseMax(lo).cwiseMin(lo + Eigen::Vector2d::Constant(grid.resolution()));
          best = std::min(best, (p - nearest).norm());
        }
      }
    }
  }
  return best;
}

class PathPlannerTest : public ::testing::TestWithParam<bool> {};  // smoothing off / on

TEST_P(PathPlannerTest, PathThroughAGapKeepsTheRadiusAndConnectsTheEnds) {
  const OccupancyGrid grid = RoomWithWall(1.0);
  PathPlannerOptions options;
  options.robot_radius_m = 0.3;
  options.smooth = GetParam();
  const PathPlanner planner(grid, options);
  const Eigen::Vector2d start(1.0, 1.0), goal(9.0, 1.0);
  const auto path = planner.Plan(start, goal);
  ASSERT_TRUE(path.ok()) << path.status().ToString();
  EXPECT_EQ(path->front(), start);
  EXPECT_EQ(path->back(), goal);
  // The wall blocks y < 5 m, so the path must climb through the gap.
  double top = 0.0;
  for (const auto& p : *path) top = std::max(top, p.y());
  EXPECT_GT(top, 5.0);
  EXPECT_GE(Clearance(grid, *path), options.robot_radius_m - 1e-9);
  for (size_t i = 0; i + 1 < path->size(); ++i) {
    EXPECT_TRUE(planner.SegmentIsTraversable((*path)[i], (*path)[i + 1]));
  }
  if (!GetParam()) {
    // Unsmoothed: grid neighbours, except the exact ends inside their cells.
    for (size_t i = 1; i + 2 < path->size(); ++i) {
      EXPECT_LE(((*path)[i + 1] - (*path)[i]).norm(), 0.05 * std::sqrt(2.0) + 1e-9);
    }
  } else {
    EXPECT_LT(path->size(), 10u);  // a handful of straight legs around the wall
  }
}

INSTANTIATE_TEST_SUITE_P(Smoothing, PathPlannerTest, ::testing::Bool());

TEST(PathPlanner, GapNarrowerThanTheRobotIsNotFound) {
  PathPlannerOptions options;
  options.robot_radius_m = 0.3;
  const PathPlanner planner(RoomWithWall(0.5), options);
  const auto path = planner.Plan({1.0, 1.0}, {9.0, 1.0});
  ASSERT_FALSE(path.ok());
  EXPECT_EQ(path.status().code(), ErrorCode::kNotFound);
}

TEST(PathPlanner, StartInsideTheInflatedWallIsInvalid) {
  PathPlannerOptions options;
  options.robot_radius_m = 0.3;
  const PathPlanner planner(RoomWithWall(1.0), options);
  const auto path = planner.Plan({4.9, 1.0}, {9.0, 1.0});
  ASSERT_FALSE(path.ok());
  EXPECT_EQ(path.status().code(), ErrorCode::kInvalidArgument);
}

TEST(PathPlanner, UnknownCellsBlockUnlessAllowed) {
  GridGeometry g;
  g.width = 60;
  g.height = 20;
  g.resolution = 0.1;
  OccupancyGrid grid(g, CellState::kFree);
  for (int y = 0; y < g.height; ++y) grid.set({30, y}, CellState::kUnknown);
  PathPlannerOptions options;
  options.robot_radius_m = 0.0;
  EXPECT_EQ(PathPlanner(grid, options).Plan({1.0, 1.0}, {5.0, 1.0}).status().code(), ErrorCode::kNotFound);
  options.unknown_is_obstacle = false;
  EXPECT_TRUE(PathPlanner(grid, options).Plan({1.0, 1.0}, {5.0, 1.0}).ok());
}

TEST(PathPlanner, CrossesAGeneratedBuildingBetweenFarCorners) {
  const auto b = GenerateBuilding(testing::SmallBuildingOptions());
  ASSERT_TRUE(b.ok());
  PathPlannerOptions options;
  options.robot_radius_m = 0.25;
  const PathPlanner planner(b->grid, options);
  // Nearest traversable cells to two opposite corners of the interior.
  const auto nearest = [&](Eigen::Vector2d p) {
    for (double r = 0.0;; r += 0.1) {
      for (double a = 0.0; a < 6.3; a += 0.1) {
        const Eigen::Vector2d q = p + r * Eigen::Vector2d(std::cos(a), std::sin(a));
        if (planner.IsTraversable(b->grid.WorldToCell(q))) return b->grid.CellToWorld(b->grid.WorldToCell(q));
      }
    }
  };
  const Eigen::Vector2d start = nearest({1.0, 1.0}), goal = nearest({47.0, 35.0});
  const auto path = planner.Plan(start, goal);
  ASSERT_TRUE(path.ok()) << path.status().ToString();
  EXPECT_GE(Clearance(b->grid, *path), options.robot_radius_m - 1e-9);
}

}  // namespace
}  // namespace placegraph::sim
