#include "service/ingest/place_id_translation.h"

#include <gtest/gtest.h>

namespace placegraph::ingest {
namespace {

// `count` keyframes the store holds in `stored` and the rebuild in `segmenter`.
void Share(PlaceIdTranslation& t, uint64_t stored, uint64_t segmenter, int count) {
  for (int i = 0; i < count; ++i) t.CountShared(stored, segmenter);
}

core::PlaceEdge EdgeOf(uint64_t id, uint64_t from, uint64_t to) {
  core::PlaceEdge e;
  e.id = id;
  e.from = from;
  e.to = to;
  return e;
}

TEST(PlaceIdTranslation, ARebuildNumberedAsStoredKeepsEveryId) {
  PlaceIdTranslation t;
  Share(t, 1, 1, 5);
  Share(t, 2, 2, 3);
  t.Match({1, 2}, {1, 2, 3}, {EdgeOf(4, 1, 2)});
  EXPECT_TRUE(t.identity());
  EXPECT_EQ(t.Place(1), 1u);
  EXPECT_EQ(t.Place(2), 2u);
  EXPECT_EQ(t.Edge(4, 1, 2), 4u);
  EXPECT_TRUE(t.RetiredAmong({1, 2}).empty());
  EXPECT_TRUE(t.UnclaimedEdges().empty());
}

TEST(PlaceIdTranslation, RenumberedPlacesTakeTheStoredIdOfTheirKeyframes) {
  PlaceIdTranslation t;
  Share(t, 1, 6, 4);
  Share(t, 2, 5, 2);
  t.Match({5, 6}, {1, 2}, {EdgeOf(9, 1, 2)});
  EXPECT_FALSE(t.identity());
  EXPECT_EQ(t.Place(6), 1u);
  EXPECT_EQ(t.Place(5), 2u);
  // The edge between the same two places keeps its id, whichever way the rebuild walked it.
  EXPECT_EQ(t.Edge(3, 5, 6), 9u);
  const core::PlaceEdge e = t.Public(EdgeOf(3, 5, 6));
  EXPECT_EQ(e.id, 9u);
  EXPECT_EQ(e.from, 2u);
  EXPECT_EQ(e.to, 1u);
}

TEST(PlaceIdTranslation, ASplitPlaceKeepsItsIdForTheLargerPartAndTheRestGetsAnIdNoClientHasSeen) {
  PlaceIdTranslation t;
  Share(t, 1, 7, 4);
  Share(t, 1, 2, 2);
  t.Match({7, 2}, {1, 2, 3}, {});  // 2 and 3: merged places the store still names
  EXPECT_EQ(t.Place(7), 1u);
  EXPECT_EQ(t.Place(2), 4u);  // 2 named another place to clients
  EXPECT_EQ(t.Place(2), 4u);
  // Places made after the rebuild: their own id when no client has seen it, else the next free.
  EXPECT_EQ(t.Place(8), 8u);
  EXPECT_EQ(t.Place(5), 9u);
}

TEST(PlaceIdTranslation, PlacesTheRebuildJoinedRetireIntoThePlaceHoldingTheirKeyframes) {
  PlaceIdTranslation t;
  Share(t, 1, 5, 3);
  Share(t, 2, 5, 2);
  Share(t, 3, 6, 1);
  t.Match({5, 6}, {1, 2, 3}, {EdgeOf(10, 1, 2), EdgeOf(11, 1, 3)});
  const std::vector<PlaceIdTranslation::Retired> retired = t.RetiredAmong({1, 2, 3});
  ASSERT_EQ(retired.size(), 1u);
  EXPECT_EQ(retired[0].stored_id, 2u);
  EXPECT_EQ(retired[0].into, 1u);
  EXPECT_EQ(t.Edge(1, 5, 6), 11u);
  // An edge into the retired place is one no rebuilt edge takes.
  EXPECT_EQ(t.UnclaimedEdges(), std::vector<uint64_t>{10});
  EXPECT_FALSE(t.identity());
}

TEST(PlaceIdTranslation, APublicPlaceNamesWhatItWasMergedIntoByItsPublicId) {
  PlaceIdTranslation t;
  Share(t, 4, 1, 2);
  Share(t, 3, 2, 2);
  t.Match({1, 2}, {3, 4}, {});
  core::Place merged;
  merged.id = 2;
  merged.merged_into = 1;
  const core::Place p = t.Public(merged);
  EXPECT_EQ(p.id, 3u);
  EXPECT_EQ(p.merged_into, 4u);
  core::Place live;
  live.id = 1;
  EXPECT_EQ(t.Public(live).merged_into, 0u);
}

TEST(PlaceIdTranslation, AnEdgeMadeAfterTheRebuildGetsAnIdAboveEveryStoredOne) {
  PlaceIdTranslation t;
  Share(t, 1, 1, 1);
  Share(t, 2, 2, 1);
  t.Match({1, 2}, {1, 2}, {EdgeOf(6, 1, 2)});
  EXPECT_EQ(t.Edge(6, 1, 2), 6u);
  EXPECT_EQ(t.Edge(2, 2, 1), 7u);  // a second edge between the same places takes no stored id twice
  EXPECT_EQ(t.Edge(6, 1, 2), 6u);
}

}  // namespace
}  // namespace placegraph::ingest
