#include "service/mapping/localization/edge_localizability.h"

#include <gtest/gtest.h>

#include "service/mapping/localization/localization_map_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;

// Two corridors alike in every way W sees: T -> END, 10 m, no objects.
fixture::Layer TwinCorridors() {
  fixture::Layer l;
  l.Junction(1, JunctionType::kT, 0, 0);
  l.Junction(2, JunctionType::kEnd, 10, 0);
  l.Junction(3, JunctionType::kT, 0, 50);
  l.Junction(4, JunctionType::kEnd, 10, 50);
  l.Edge(1, 1, 2);
  l.Edge(2, 3, 4);
  return l;
}

TEST(EdgeLocalizability, TwinCorridorsCannotBeToldApart) {
  const LocalizationMap map = TwinCorridors().Map();
  const auto s = EdgeSeparations(map, PathLocalizerOptions());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s.at(1), 0.0);
  EXPECT_DOUBLE_EQ(s.at(2), 0.0);
}

TEST(EdgeLocalizability, AnObjectSetsItsCorridorApart) {
  fixture::Layer l = TwinCorridors();
  l.Object(1, 1, 62, 4.0);  // a chair 4 m along the first corridor only
  const LocalizationMap map = l.Map();
  const auto s = EdgeSeparations(map, PathLocalizerOptions());
  // Its traversal sees the chair where the twin has none (f_i = 0.8), and the other way round.
  EXPECT_GT(s.at(1), 0.05);
  EXPECT_GT(s.at(2), 0.05);
  EXPECT_LE(s.at(1), 1.0);
}

TEST(EdgeLocalizability, AnEdgeOnlyItsReverseFitsIsSeparatedByItsEndTypes) {
  fixture::Layer l;
  l.Junction(1, JunctionType::kCross, 0, 0);
  l.Junction(2, JunctionType::kL, 30, 0);
  l.Junction(3, JunctionType::kEnd, 30, 4);
  l.Edge(1, 1, 2);
  l.Edge(2, 2, 3);
  const LocalizationMap map = l.Map();
  // No other edge is near 30 m long, so the only other path inside the length gate is the same
  // corridor travelled backwards, with both end types wrong: W = (f_j 0.125 + 1) / 2 against the
  // true traversal's (1 + 1) / 2, Eq. 3 and 4.
  EXPECT_NEAR(EdgeSeparations(map, PathLocalizerOptions()).at(1), 1.0 - (0.125 + 1.0) / 2.0, 1e-9);
}

TEST(EdgeLocalizability, SeparationIsTheLowerOfTheTwoDirections) {
  fixture::Layer l = TwinCorridors();
  l.Junction(5, JunctionType::kL, 10, 20);
  l.Edge(3, 2, 5);  // END(2) -> L(5): the twin's END(4) has no such corridor
  const LocalizationMap map = l.Map();
  for (uint32_t d = 0; d < map.edges().size(); d += 2) {
    const double both = EdgeSeparations(map, PathLocalizerOptions()).at(map.edges()[d].edge_id);
    EXPECT_DOUBLE_EQ(both, std::min(TraversalSeparation(map, d, PathLocalizerOptions()),
                                    TraversalSeparation(map, Reverse(d), PathLocalizerOptions())));
  }
}

}  // namespace
}  // namespace placegraph::mapping::localization
