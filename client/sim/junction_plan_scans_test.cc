#include "client/sim/junction_plan_scans.h"

#include <array>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

JunctionScanSetOptions Options() {
  JunctionScanSetOptions o;
  o.building = testing::SmallBuildingOptions();
  return o;
}

TEST(DrawPlanJunctionScans, AsRobotsMeetThemTheCountIsExactAndMostlyNone) {
  auto world = MakeGeneratedWorld(testing::SmallBuildingOptions(3), LandmarkOptions{});
  ASSERT_TRUE(world.ok());
  PlanScanDraw draw;
  draw.scans = 100;
  auto scans = DrawPlanJunctionScans(*world, {kCorridorLabel}, Options(), draw);
  ASSERT_TRUE(scans.ok()) << scans.status().ToString();
  ASSERT_EQ(scans->size(), 100u);
  int none = 0;
  for (const LabelledScan& s : *scans) none += s.truth == core::JunctionType::kNone ? 1 : 0;
  EXPECT_GT(none, 50);
  // Same seed, same scans.
  auto again = DrawPlanJunctionScans(*world, {kCorridorLabel}, Options(), draw);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ((*again)[42].scan.ranges_m, (*scans)[42].scan.ranges_m);
}

TEST(DrawPlanJunctionScans, BalancedDrawsAtMostAFifthOfEachClassAndFindsTheJunctions) {
  auto world = MakeGeneratedWorld(testing::SmallBuildingOptions(3), LandmarkOptions{});
  ASSERT_TRUE(world.ok());
  PlanScanDraw draw;
  draw.scans = 100;
  draw.balanced = true;
  draw.building = 7;
  auto scans = DrawPlanJunctionScans(*world, {kCorridorLabel}, Options(), draw);
  ASSERT_TRUE(scans.ok()) << scans.status().ToString();
  std::array<int, 5> counts{};
  for (const LabelledScan& s : *scans) {
    ++counts[static_cast<size_t>(s.truth)];
    EXPECT_EQ(s.building, 7);
  }
  for (const int n : counts) EXPECT_LE(n, 20);
  EXPECT_EQ(counts[0], 20);
  EXPECT_GT(counts[static_cast<size_t>(core::JunctionType::kL)], 0) << "every generated building has corners";
}

TEST(DrawPlanJunctionScans, APlanWithoutCorridorsIsRefused) {
  auto world = MakeGeneratedWorld(testing::SmallBuildingOptions(3), LandmarkOptions{});
  ASSERT_TRUE(world.ok());
  auto scans = DrawPlanJunctionScans(*world, {}, Options(), PlanScanDraw{});
  EXPECT_EQ(scans.status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace placegraph::sim
