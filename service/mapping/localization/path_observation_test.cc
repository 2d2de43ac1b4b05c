#include "service/mapping/localization/path_observation.h"

#include <gtest/gtest.h>

#include <numbers>

#include "service/mapping/localization/localization_map_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;

TEST(ObservePath, FromANodeToInsideAnEdge) {
  const LocalizationMap map = fixture::Corner().Map();
  const core::LocalizeRequest r = ObservePath(map, {{0, 2}, 0, 3});
  EXPECT_TRUE(r.first_node_detected);
  EXPECT_EQ(r.first_junction, JunctionType::kT);
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].junction, JunctionType::kL);
  EXPECT_FLOAT_EQ(r.steps[0].travelled_m, 20);
  EXPECT_NEAR(r.steps[0].turn_rad, std::numbers::pi / 2, 1e-6);
  ASSERT_EQ(r.steps[0].objects.size(), 1u);
  EXPECT_EQ(r.steps[1].junction, JunctionType::kNone);
  EXPECT_FLOAT_EQ(r.steps[1].travelled_m, 3);
  EXPECT_TRUE(r.steps[1].objects.empty());  // the object at 4 m is not passed yet
}

TEST(ObservePath, StartingInsideAnEdgeMissesTheFirstNode) {
  const LocalizationMap map = fixture::Corner().Map();
  const core::LocalizeRequest r = ObservePath(map, {{0}, 8, 20});
  EXPECT_FALSE(r.first_node_detected);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_FLOAT_EQ(r.steps[0].travelled_m, 12);
  ASSERT_EQ(r.steps[0].objects.size(), 1u);
  EXPECT_FLOAT_EQ(r.steps[0].objects[0].d_n_m, 4);  // from where travel began
}

TEST(RandomTravel, WalksConnectedEdgesAndAlwaysHoldsANode) {
  const fixture::Layer layer = fixture::RandomLayer(5, 3);
  const LocalizationMap map = layer.Map();
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    const PathTravel t = RandomTravel(map, 1 + trial % 4, rng);
    ASSERT_EQ(t.edges.size(), 1u + trial % 4);
    for (size_t k = 1; k < t.edges.size(); ++k) EXPECT_EQ(map.edges()[t.edges[k]].from, map.edges()[t.edges[k - 1]].to);
    const core::LocalizeRequest r = ObservePath(map, t);
    EXPECT_TRUE(r.first_node_detected || r.steps[0].junction != JunctionType::kNone) << "trial " << trial;
  }
}

}  // namespace
}  // namespace placegraph::mapping::localization
