#include "service/mapping/localization/ranked_paths.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/mapping/localization/localization_map_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;
using ::testing::ElementsAre;

LocalizationMap Triangle() {
  fixture::Layer l;
  l.Junction(1, JunctionType::kL, 0, 0);
  l.Junction(2, JunctionType::kL, 10, 0);
  l.Junction(3, JunctionType::kL, 0, 10);
  l.Edge(1, 1, 2);
  l.Edge(2, 1, 3);
  l.Edge(3, 2, 3);
  return l.Map();
}

TEST(JunctionIds, FirstStartThenEveryEnd) {
  const LocalizationMap map = Triangle();
  EXPECT_THAT(JunctionIds(map, {0, 4}), ElementsAre(1u, 2u, 3u));
}

TEST(RankedPaths, KeepsTheKBestBestFirst) {
  const LocalizationMap map = Triangle();
  RankedPaths best(map, 2);
  best.Offer({{0}, 0.3});
  best.Offer({{2}, 0.9});
  best.Offer({{4}, 0.5});
  ASSERT_EQ(best.paths().size(), 2u);
  EXPECT_EQ(best.paths()[0].weight, 0.9);
  EXPECT_EQ(best.paths()[1].weight, 0.5);
  EXPECT_EQ(best.threshold(), 0.5);
}

TEST(RankedPaths, ThresholdIsMinusInfinityUntilFull) {
  const LocalizationMap map = Triangle();
  RankedPaths best(map, 2);
  best.Offer({{0}, 0.3});
  EXPECT_LT(best.threshold(), -1e300);
}

TEST(RankedPaths, EqualWeightsRankByJunctionIds) {
  const LocalizationMap map = Triangle();
  RankedPaths best(map, 2);
  best.Offer({{3}, 0.5});  // 3 -> 1
  best.Offer({{1}, 0.5});  // 2 -> 1
  best.Offer({{0}, 0.5});  // 1 -> 2
  ASSERT_EQ(best.paths().size(), 2u);
  EXPECT_THAT(JunctionIds(map, best.paths()[0].edges), ElementsAre(1u, 2u));
  EXPECT_THAT(JunctionIds(map, best.paths()[1].edges), ElementsAre(2u, 1u));
}

}  // namespace
}  // namespace placegraph::mapping::localization
