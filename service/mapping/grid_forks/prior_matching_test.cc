#include "service/mapping/grid_forks/prior_matching.h"

#include <gtest/gtest.h>

#include "service/core/junction_graph.h"

namespace placegraph::mapping::grid_forks {
namespace {

using core::JunctionOrigin;
using core::JunctionType;

constexpr uint64_t kPrior1 = core::kPriorIdBase + 1;
constexpr uint64_t kPrior2 = core::kPriorIdBase + 2;

core::JunctionInfo Observed(uint64_t id, JunctionType type, double x, double y) {
  core::JunctionInfo j;
  j.junction_id = id;
  j.type = type;
  j.x = x;
  j.y = y;
  j.observations = 10;
  return j;
}

const std::vector<core::PriorJunction> kPrior = {{JunctionType::kT, 0.0, 0.0}, {JunctionType::kL, 10.0, 0.0}};
const std::vector<core::PriorCorridor> kCorridor = {{0, 1, 10.0, 1.6}};

TEST(MergePriorLayer, WithoutRobotsThePriorIsTheLayer) {
  const MergedJunctionLayer merged = MergePriorLayer({}, {}, kPrior, kCorridor, PriorMatchOptions{});
  ASSERT_EQ(merged.junctions.size(), 2u);
  EXPECT_EQ(merged.junctions[0].junction_id, kPrior1);
  EXPECT_EQ(merged.junctions[0].origin, JunctionOrigin::kPrior);
  EXPECT_EQ(merged.junctions[1].type, JunctionType::kL);
  ASSERT_EQ(merged.edges.size(), 1u);
  EXPECT_EQ(merged.edges[0].from_id, kPrior1);
  EXPECT_EQ(merged.edges[0].to_id, kPrior2);
  EXPECT_DOUBLE_EQ(merged.edges[0].width_m, 1.6);
}

TEST(MergePriorLayer, SameTypeNearbyConfirmsAndTheCorridorJoinsTheObservedJunction) {
  const MergedJunctionLayer merged =
      MergePriorLayer({Observed(7, JunctionType::kT, 0.6, 0.4)}, {}, kPrior, kCorridor, PriorMatchOptions{});
  ASSERT_EQ(merged.junctions.size(), 2u) << "the confirmed prior is not listed twice";
  EXPECT_EQ(merged.junctions[0].junction_id, 7u);
  EXPECT_EQ(merged.junctions[0].origin, JunctionOrigin::kConfirmed);
  EXPECT_EQ(merged.junctions[0].matched_id, kPrior1);
  EXPECT_EQ(merged.junctions[1].origin, JunctionOrigin::kPrior);
  ASSERT_EQ(merged.edges.size(), 1u);
  EXPECT_EQ(merged.edges[0].from_id, 7u);
  EXPECT_EQ(merged.edges[0].to_id, kPrior2);
}

TEST(MergePriorLayer, OtherTypeNearbyContradicts) {
  const MergedJunctionLayer merged =
      MergePriorLayer({Observed(3, JunctionType::kCross, 10.5, 0.0)}, {}, kPrior, kCorridor, PriorMatchOptions{});
  ASSERT_EQ(merged.junctions.size(), 3u);
  EXPECT_EQ(merged.junctions[0].origin, JunctionOrigin::kObserved);
  EXPECT_EQ(merged.junctions[2].junction_id, kPrior2);
  EXPECT_EQ(merged.junctions[2].origin, JunctionOrigin::kContradicted);
  EXPECT_EQ(merged.junctions[2].matched_id, 3u);
}

TEST(MergePriorLayer, FarObservedJunctionLeavesThePriorAlone) {
  const MergedJunctionLayer merged =
      MergePriorLayer({Observed(3, JunctionType::kT, 3.0, 0.0)}, {}, kPrior, kCorridor, PriorMatchOptions{});
  EXPECT_EQ(merged.junctions[0].origin, JunctionOrigin::kObserved);
  EXPECT_EQ(merged.junctions[1].origin, JunctionOrigin::kPrior);
  EXPECT_EQ(merged.junctions[2].origin, JunctionOrigin::kPrior);
}

TEST(PriorMatchOptions, RadiusMustBePositive) {
  PriorMatchOptions options;
  options.match_radius_m = 0.0;
  EXPECT_FALSE(options.Validate().ok());
}

}  // namespace
}  // namespace placegraph::mapping::grid_forks
