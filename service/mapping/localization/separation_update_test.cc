#include "service/mapping/localization/separation_update.h"

#include <gtest/gtest.h>

#include "service/mapping/localization/edge_localizability.h"
#include "service/mapping/localization/localization_map_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;

// Two T -> END corridors of 10 m and one of 40 m: the long one is no candidate of the short ones.
fixture::Layer ShortAndLong() {
  fixture::Layer l;
  l.Junction(1, JunctionType::kT, 0, 0);
  l.Junction(2, JunctionType::kEnd, 10, 0);
  l.Junction(3, JunctionType::kT, 0, 50);
  l.Junction(4, JunctionType::kEnd, 10, 50);
  l.Junction(5, JunctionType::kT, 0, 100);
  l.Junction(6, JunctionType::kEnd, 40, 100);
  l.Edge(1, 1, 2);
  l.Edge(2, 3, 4);
  l.Edge(3, 5, 6);
  return l;
}

void ExpectUpdateIsTheFullComputation(const fixture::Layer& before, const fixture::Layer& after, size_t localized) {
  const PathLocalizerOptions options;
  const LocalizationMap was = before.Map(), now = after.Map();
  size_t count = 0;
  const auto updated = UpdateEdgeSeparations(was, now, EdgeSeparations(was, options), options, &count);
  EXPECT_EQ(updated, EdgeSeparations(now, options));
  EXPECT_EQ(count, localized);
}

TEST(UpdateEdgeSeparations, AnObjectOnAShortCorridorLeavesTheLongOneAlone) {
  fixture::Layer after = ShortAndLong();
  after.Object(1, 1, 62, 4.0);
  ExpectUpdateIsTheFullComputation(ShortAndLong(), after, 2);  // edge 1 and its twin 2, not 3
}

TEST(UpdateEdgeSeparations, ARetypedJunctionReachesItsEdgesAndTheirCandidates) {
  fixture::Layer after = ShortAndLong();
  after.junctions[5].type = JunctionType::kL;  // junction 6, the long corridor's end
  ExpectUpdateIsTheFullComputation(ShortAndLong(), after, 1);
}

TEST(UpdateEdgeSeparations, AddedAndRemovedEdgesAreFollowed) {
  fixture::Layer after = ShortAndLong();
  after.edges.erase(after.edges.begin() + 1);  // edge 2 gone: edge 1 has no twin now
  after.Junction(7, JunctionType::kEnd, 0, 140);
  after.Edge(4, 5, 7);  // 40 m: a twin of edge 3's length
  ExpectUpdateIsTheFullComputation(ShortAndLong(), after, 3);
}

TEST(UpdateEdgeSeparations, NothingChangedLocalizesNothing) {
  ExpectUpdateIsTheFullComputation(fixture::RandomLayer(6, 3), fixture::RandomLayer(6, 3), 0);
}

TEST(UpdateEdgeSeparations, ARandomFloorAgreesWithTheFullComputation) {
  fixture::Layer before = fixture::RandomLayer(8, 5), after = before;
  after.Object(after.edges[3].edge_id, after.edges[3].from_id, 2, 1.0);
  after.edges[10].length_m += 3.0;
  const PathLocalizerOptions options;
  const LocalizationMap was = before.Map(), now = after.Map();
  size_t count = 0;
  EXPECT_EQ(UpdateEdgeSeparations(was, now, EdgeSeparations(was, options), options, &count), EdgeSeparations(now, options));
  EXPECT_GE(count, 2u);
  EXPECT_LE(count, after.edges.size());
}

}  // namespace
}  // namespace placegraph::mapping::localization
