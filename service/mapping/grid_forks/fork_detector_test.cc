#include "service/mapping/grid_forks/fork_detector.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "service/mapping/grid_forks/test_grids.h"

namespace placegraph::mapping::grid_forks {
namespace {

using core::JunctionType;
using testing::Carve;
using testing::WallGrid;

ForkMap Detect(const FreeSpaceGrid& grid) {
  auto map = DetectForks(grid, GridForkOptions{});
  EXPECT_TRUE(map.ok()) << map.status().ToString();
  return map.ok() ? *map : ForkMap{};
}

std::vector<const GridFork*> OfType(const ForkMap& map, JunctionType type) {
  std::vector<const GridFork*> out;
  for (const GridFork& f : map.forks) {
    if (f.type == type) out.push_back(&f);
  }
  return out;
}

// A 1.6 m corridor along y = 10 from x = 1 to 19 and one along x = 10 from y = 1 to 19.
TEST(DetectForks, PlusIsOneCrossAndFourDeadEnds) {
  FreeSpaceGrid grid = WallGrid(20, 20);
  Carve(grid, 1, 9.2, 19, 10.8);
  Carve(grid, 9.2, 1, 10.8, 19);
  const ForkMap map = Detect(grid);
  const auto cross = OfType(map, JunctionType::kCross);
  ASSERT_EQ(cross.size(), 1u);
  EXPECT_LT((cross[0]->position - Eigen::Vector2d(10, 10)).norm(), 0.3);
  EXPECT_EQ(cross[0]->roads.size(), 4u);
  EXPECT_EQ(OfType(map, JunctionType::kEnd).size(), 4u);
  EXPECT_EQ(map.forks.size(), 5u);
  // The cross links to each dead end, about 8 m away, through 1.6 m of corridor.
  ASSERT_EQ(map.corridors.size(), 4u);
  for (const CorridorLink& link : map.corridors) {
    EXPECT_NEAR(link.length_m, 8.0, 1.5);
    EXPECT_NEAR(link.width_m, 1.6, 0.15);
  }
}

TEST(DetectForks, TeeIsOneT) {
  FreeSpaceGrid grid = WallGrid(20, 12);
  Carve(grid, 1, 9.2, 19, 10.8);
  Carve(grid, 9.2, 1, 10.8, 10);
  const ForkMap map = Detect(grid);
  const auto tee = OfType(map, JunctionType::kT);
  ASSERT_EQ(tee.size(), 1u);
  EXPECT_LT((tee[0]->position - Eigen::Vector2d(10, 10)).norm(), 0.4);
  EXPECT_EQ(tee[0]->roads.size(), 3u);
  for (const Road& r : tee[0]->roads) EXPECT_NEAR(r.width_m, 1.6, 0.2);
  EXPECT_EQ(OfType(map, JunctionType::kEnd).size(), 3u);
  EXPECT_TRUE(OfType(map, JunctionType::kL).empty());
  EXPECT_TRUE(OfType(map, JunctionType::kCross).empty());
}

TEST(DetectForks, CornerIsOneL) {
  FreeSpaceGrid grid = WallGrid(12, 12);
  Carve(grid, 1, 9.2, 10.8, 10.8);
  Carve(grid, 9.2, 1, 10.8, 10.8);
  const ForkMap map = Detect(grid);
  const auto l = OfType(map, JunctionType::kL);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_LT((l[0]->position - Eigen::Vector2d(10, 10)).norm(), 0.5);
  EXPECT_EQ(OfType(map, JunctionType::kEnd).size(), 2u);
  EXPECT_EQ(map.forks.size(), 3u);
}

TEST(DetectForks, StraightCorridorHasOnlyItsTwoDeadEnds) {
  FreeSpaceGrid grid = WallGrid(20, 4);
  Carve(grid, 1, 1.2, 19, 2.8);
  const ForkMap map = Detect(grid);
  const auto ends = OfType(map, JunctionType::kEnd);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(map.forks.size(), 2u);
  const double left = std::min(ends[0]->position.x(), ends[1]->position.x());
  const double right = std::max(ends[0]->position.x(), ends[1]->position.x());
  // Each END stands in the dead end's region: where the scan sees only the way back (within ~R of the end wall).
  EXPECT_LT(left, 3.5);
  EXPECT_GT(right, 16.5);
  ASSERT_EQ(map.corridors.size(), 1u);
  EXPECT_NEAR(map.corridors[0].length_m, right - left, 0.5);
}

// A 0.9 m door from the corridor into a 4 m x 4 m room: a door is no road, so no T.
TEST(DetectForks, DoorIntoARoomMakesNoFork) {
  FreeSpaceGrid grid = WallGrid(20, 8);
  Carve(grid, 1, 1.2, 19, 2.8);
  Carve(grid, 9.55, 2.8, 10.45, 3.0);  // the door, through a 0.2 m wall
  Carve(grid, 8, 3.0, 12, 7);         // the room
  const ForkMap map = Detect(grid);
  EXPECT_TRUE(OfType(map, JunctionType::kT).empty());
  EXPECT_TRUE(OfType(map, JunctionType::kL).empty());
  EXPECT_EQ(OfType(map, JunctionType::kEnd).size(), 2u);
}

TEST(DetectForks, EmptyGridIsRejected) {
  const auto map = DetectForks(FreeSpaceGrid{}, GridForkOptions{});
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.status().code(), ErrorCode::kInvalidArgument);
}

TEST(DetectForks, BadOptionsAreRejected) {
  GridForkOptions options;
  options.theta_th1_deg = 0.0;
  const auto map = DetectForks(WallGrid(4, 4), options);
  ASSERT_FALSE(map.ok());
  EXPECT_NE(map.status().message().find("theta_th1_deg"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::grid_forks
