#include "service/mapping/junction_layer/patrol_passes.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::junction_layer {
namespace {

TEST(PatrolPasses, APassStartsStraightAndEndsWhenTheRobotLeavesTheRadius) {
  PatrolPasses passes({});
  EXPECT_TRUE(passes.Step("r1", 0.0, 0, 0.0, {{7, 1.2}}, true, std::nullopt).empty());
  EXPECT_TRUE(passes.Step("r1", 0.5, 0, 0.1, {{7, 0.3}}, true, 7).empty());
  EXPECT_TRUE(passes.Step("r1", 1.0, 0, 0.2, {{7, 0.9}}, true, std::nullopt).empty());
  std::vector<EndedPass> ended = passes.Step("r1", 1.5, 0, 0.2, {}, true, std::nullopt);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].cluster, 7u);
  EXPECT_TRUE(ended[0].pass.observed);
  EXPECT_DOUBLE_EQ(ended[0].pass.closest_m, 0.3);
  EXPECT_DOUBLE_EQ(ended[0].pass.odometer_m, 0.5) << "where the robot came closest";
  EXPECT_DOUBLE_EQ(ended[0].pass.entry_yaw, 0.0);
  EXPECT_DOUBLE_EQ(ended[0].pass.exit_yaw, 0.2);
}

TEST(PatrolPasses, APassThatNeverObservedTheClusterSaysSo) {
  PatrolPasses passes({});
  passes.Step("r1", 0.0, 0, 0.0, {{7, 0.5}}, true, std::nullopt);
  std::vector<EndedPass> ended = passes.Step("r1", 2.0, 0, 0.0, {}, true, std::nullopt);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_FALSE(ended[0].pass.observed);
}

TEST(PatrolPasses, APassOfARobotThatOnlyTurnedThereHadNoChanceToObserve) {
  PatrolPasses passes({});
  EXPECT_TRUE(passes.Step("r1", 0.0, 0, 0.0, {{7, 0.5}}, false, std::nullopt).empty());
  std::vector<EndedPass> ended = passes.Step("r1", 2.0, 0, 1.0, {}, false, std::nullopt);
  ASSERT_EQ(ended.size(), 1u) << "it passed (a corridor edge runs through it)";
  EXPECT_FALSE(ended[0].pass.straight) << "but cannot have missed it";
}

TEST(PatrolPasses, EachRobotHasItsOwnPassesAndMergedClustersCarryThem) {
  PatrolPasses passes({});
  passes.Step("r1", 0.0, 0, 0.0, {{7, 0.5}}, true, std::nullopt);
  passes.Step("r2", 0.0, 0, 0.0, {{8, 0.5}}, true, 8);
  passes.Merge(8, 7);
  EXPECT_TRUE(passes.Step("r2", 0.5, 0, 0.0, {{7, 0.4}}, true, std::nullopt).empty());
  std::vector<EndedPass> ended = passes.Step("r2", 3.0, 0, 0.0, {}, true, std::nullopt);
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].cluster, 7u);
  EXPECT_TRUE(ended[0].pass.observed) << "the merged cluster's observation counts";
  passes.Forget(7);
  EXPECT_TRUE(passes.Step("r1", 3.0, 0, 0.0, {}, true, std::nullopt).empty()) << "forgotten: r1's pass ends unreported";
}

TEST(PatrolOptions, ValidateNamesTheBrokenRule) {
  EXPECT_TRUE(PatrolOptions{}.Validate().ok());
  EXPECT_EQ(PatrolOptions{.pass_radius_m = -1}.Validate().message(), "pass_radius_m must be > 0");
  EXPECT_EQ(PatrolOptions{.max_missed_passes = 0}.Validate().message(), "max_missed_passes must be >= 1");
}

}  // namespace
}  // namespace placegraph::mapping::junction_layer
