#include "service/mapping/localization/localization_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "service/mapping/localization/localization_map_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;
using ::testing::ElementsAre;

fixture::Layer OneCorridor() {
  fixture::Layer l;
  l.Junction(4, JunctionType::kT, 0, 0);
  l.Junction(5, JunctionType::kEnd, 20, 0);
  l.Edge(7, 4, 5, 20.5);
  return l;
}

TEST(LocalizationMap, EachCorridorIsTravelledBothWays) {
  const fixture::Layer l = OneCorridor();
  const LocalizationMap map = l.Map();
  ASSERT_EQ(map.edges().size(), 2u);
  const DirectedEdge &there = map.edges()[0], &back = map.edges()[Reverse(0)];
  EXPECT_EQ(map.junctions()[there.from].id, 4u);
  EXPECT_EQ(map.junctions()[back.from].id, 5u);
  EXPECT_EQ(there.edge_id, 7u);
  EXPECT_EQ(back.length_m, 20.5);
  EXPECT_NEAR(there.heading_rad, 0, 1e-12);
  EXPECT_NEAR(std::abs(back.heading_rad), std::numbers::pi, 1e-12);
  EXPECT_THAT(map.outgoing(there.from), ElementsAre(0u));
}

TEST(LocalizationMap, ObjectsAreSeenFromTheOtherEndTurnedRound) {
  fixture::Layer l = OneCorridor();
  l.Object(7, 4, 1, 3.0, 1.87, 0);
  const LocalizationMap map = l.Map();
  ASSERT_EQ(map.objects(0).size(), 1u);
  ASSERT_EQ(map.objects(1).size(), 1u);
  EXPECT_EQ(map.objects(0)[0].d_n_m, 3.0);
  EXPECT_EQ(map.objects(1)[0].d_n_m, 17.5);  // length - d_n from the far end
}

TEST(LocalizationMap, VisibilityKeepsAnObjectToOneDirection) {
  fixture::Layer l = OneCorridor();
  l.Object(7, 4, 1, 3.0, 0, 1);    // only travelling away from 4
  l.Object(7, 4, 2, -0.55, 0, -1);  // only travelling towards 4
  const LocalizationMap map = l.Map();
  ASSERT_EQ(map.objects(0).size(), 1u);
  EXPECT_EQ(map.objects(0)[0].class_id, 1);
  ASSERT_EQ(map.objects(1).size(), 1u);
  EXPECT_EQ(map.objects(1)[0].class_id, 2);
  EXPECT_NEAR(map.objects(1)[0].d_n_m, 21.05, 1e-12);
}

TEST(LocalizationMap, EdgesToUnknownJunctionsAndBadLengthsAreDropped) {
  fixture::Layer l = OneCorridor();
  l.Edge(8, 4, 99, 3.0);
  l.Edge(9, 4, 5, NAN);
  l.Edge(10, 5, 5, 1.0);
  const LocalizationMap map = l.Map();
  EXPECT_EQ(map.edges().size(), 2u);
  EXPECT_EQ(JunctionCount(map), 2u);
}

TEST(LocalizationMap, EdgesAreGroupedByEndTypesShortestFirst) {
  fixture::Layer l = OneCorridor();
  l.Junction(6, JunctionType::kEnd, 0, 5);
  l.Edge(8, 4, 6, 5.0);
  const LocalizationMap map = l.Map();
  const auto t_to_end = map.by_types(JunctionType::kT, JunctionType::kEnd);
  ASSERT_EQ(t_to_end.size(), 2u);
  EXPECT_EQ(map.edges()[t_to_end[0]].edge_id, 8u);
  EXPECT_EQ(map.edges()[t_to_end[1]].edge_id, 7u);
  EXPECT_EQ(map.by_types(JunctionType::kEnd, JunctionType::kT).size(), 2u);
}

}  // namespace
}  // namespace placegraph::mapping::localization
