#include "client/sim/prior_corridor_grid.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

TEST(MakePriorCorridorGrid, TypesFollowEachJunctionsCorridors) {
  const core::ImportPriorRequest grid = MakePriorCorridorGrid("m", {.columns = 6, .rows = 5, .seed = 3});
  ASSERT_EQ(grid.junctions.size(), 30u);
  std::vector<int> degree(grid.junctions.size());
  for (const core::PriorCorridor& c : grid.corridors) {
    EXPECT_LT(c.from_index, c.to_index);
    EXPECT_GE(c.length_m, 6);
    EXPECT_LT(c.length_m, 18 * 1.1);
    ++degree[c.from_index];
    ++degree[c.to_index];
  }
  // Corners of the ring are L, its other junctions T or CROSS; no junction is left without type.
  EXPECT_EQ(grid.junctions[0].type, core::JunctionType::kL);
  EXPECT_EQ(grid.junctions[29].type, core::JunctionType::kL);
  for (size_t n = 0; n < grid.junctions.size(); ++n) {
    EXPECT_NE(grid.junctions[n].type, core::JunctionType::kNone) << n;
    if (degree[n] == 4) EXPECT_EQ(grid.junctions[n].type, core::JunctionType::kCross) << n;
    if (degree[n] == 1) EXPECT_EQ(grid.junctions[n].type, core::JunctionType::kEnd) << n;
  }
}

TEST(MakePriorCorridorGrid, ALatticePointWithoutCorridorsIsNoJunction) {
  // Every inner corridor walled off: the inner 2 x 1 points of a 4 x 3 lattice are left out.
  const core::ImportPriorRequest grid =
      MakePriorCorridorGrid("m", {.columns = 4, .rows = 3, .missing_edge_probability = 1});
  EXPECT_EQ(grid.junctions.size(), 10u);
  for (const core::PriorJunction& j : grid.junctions) EXPECT_NE(j.type, core::JunctionType::kNone);
  for (const core::PriorCorridor& c : grid.corridors) EXPECT_LT(c.to_index, grid.junctions.size());
}

TEST(ObserveWalk, StepsAreTheCorridorsAndTurnsOfTheWalk) {
  const core::ImportPriorRequest grid =
      MakePriorCorridorGrid("m", {.columns = 3, .rows = 3, .missing_edge_probability = 0, .length_excess = 0});
  // 0 (0,0) east to 1, north to 4, on north to 7: a left turn at 1, straight at 4.
  const core::LocalizeRequest r = ObserveWalk(grid, {0, 1, 4, 7});
  EXPECT_TRUE(r.first_node_detected);
  EXPECT_EQ(r.first_junction, core::JunctionType::kL);
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[0].junction, core::JunctionType::kT);
  EXPECT_FLOAT_EQ(r.steps[0].travelled_m, static_cast<float>(grid.junctions[1].x));
  EXPECT_NEAR(r.steps[0].turn_rad, std::numbers::pi / 2, 1e-6);
  EXPECT_EQ(r.steps[1].junction, core::JunctionType::kCross);
  EXPECT_NEAR(r.steps[1].turn_rad, 0, 1e-6);
  EXPECT_EQ(r.steps[2].junction, core::JunctionType::kT);
}

TEST(RandomWalk, FollowsCorridorsWithoutTurningBack) {
  const core::ImportPriorRequest grid = MakePriorCorridorGrid("m", {.seed = 5});
  const std::vector<size_t> walk = RandomWalk(grid, 4, 11);
  ASSERT_EQ(walk.size(), 5u);
  for (size_t k = 2; k < walk.size(); ++k) EXPECT_NE(walk[k], walk[k - 2]);
  EXPECT_EQ(ObserveWalk(grid, walk).steps.size(), 4u);  // asserts each hop is a corridor
}

}  // namespace
}  // namespace placegraph::sim
