#include "service/mapping/grid_forks/corridor_regions.h"

#include <gtest/gtest.h>

#include "service/mapping/grid_forks/test_grids.h"
#include "service/mapping/grid_forks/wall_clearance.h"

namespace placegraph::mapping::grid_forks {
namespace {

// A 1.6 m x 18 m corridor and a 4 m x 4 m room behind a 0.9 m door.
TEST(CorridorRegions, ADoorCutsTheRoomOffAndOnlyTheCorridorIsOne) {
  FreeSpaceGrid grid = testing::WallGrid(20, 8);
  testing::Carve(grid, 1, 1.2, 19, 2.8);
  testing::Carve(grid, 9.55, 2.8, 10.45, 3.0);
  testing::Carve(grid, 8, 3.0, 12, 7);
  const auto clearance = WallClearance(grid);
  const auto skeleton = SkeletonCandidates(grid, clearance, 0.55, 0.2, 120.0);
  const CorridorRegions regions(grid, clearance, skeleton, 0.55, 0.2, 4.0, 5.0);
  EXPECT_TRUE(regions.InCorridor(grid.CellOf({5.0, 2.0})));
  EXPECT_FALSE(regions.InCorridor(grid.CellOf({10.0, 5.0}))) << "the room";
  EXPECT_FALSE(regions.InCorridor(grid.CellOf({10.0, 7.5}))) << "a wall";
}

TEST(CorridorRegions, AspectZeroKeepsEveryPiece) {
  FreeSpaceGrid grid = testing::WallGrid(8, 8);
  testing::Carve(grid, 1, 1, 7, 7);
  const auto clearance = WallClearance(grid);
  const auto skeleton = SkeletonCandidates(grid, clearance, 0.55, 0.2, 120.0);
  EXPECT_FALSE(CorridorRegions(grid, clearance, skeleton, 0.55, 0.2, 4.0, 5.0).InCorridor(grid.CellOf({4.0, 4.0})));
  EXPECT_TRUE(CorridorRegions(grid, clearance, skeleton, 0.55, 0.2, 10.0, 0.0).InCorridor(grid.CellOf({4.0, 4.0})));
}

}  // namespace
}  // namespace placegraph::mapping::grid_forks
