#include "client/eval/place_scorer.h"

#include <gtest/gtest.h>

namespace placegraph::eval {
namespace {

// `rooms[i]` keyframes of room i + 1, each placed in `place(i, j)`.
template <typename PlaceOf>
std::vector<ScoredKeyframe> Keyframes(const std::vector<int>& rooms, PlaceOf place) {
  std::vector<ScoredKeyframe> keyframes;
  for (size_t i = 0; i < rooms.size(); ++i) {
    for (int j = 0; j < rooms[i]; ++j) keyframes.push_back({static_cast<uint32_t>(i + 1), place(i, j)});
  }
  return keyframes;
}

TEST(ScorePlaces, PerfectMapHasPrecisionAndRecallOneAndNoRedundancy) {
  const PlaceScore s = ScorePlaces(Keyframes({5, 3, 8, 2}, [](size_t room, int) { return 100 + room; }));
  EXPECT_EQ(s.tp, 4);
  EXPECT_EQ(s.fp, 0);
  EXPECT_EQ(s.fn, 0);
  EXPECT_EQ(s.ntn, 4);
  EXPECT_EQ(s.rtn, 4);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.rr, 0.0);
}

TEST(ScorePlaces, EveryKeyframeItsOwnNodeScoresWhatTheFormulasSay) {
  uint64_t next = 1;
  const PlaceScore s = ScorePlaces(Keyframes({4, 3, 2}, [&](size_t, int) { return next++; }));
  // 9 nodes over 3 rooms: one TP per room, the other 6 FP.
  EXPECT_EQ(s.ntn, 9);
  EXPECT_EQ(s.rtn, 3);
  EXPECT_EQ(s.tp, 3);
  EXPECT_EQ(s.fp, 6);
  EXPECT_EQ(s.fn, 0);
  EXPECT_DOUBLE_EQ(s.precision, 3.0 / 9.0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_DOUBLE_EQ(s.rr, (9.0 - 3.0) / 3.0);
}

TEST(ScorePlaces, UnvisitedRoomIsNotCounted) {
  // The building has rooms 1..5; the robots only entered 2 and 4.
  const PlaceScore s = ScorePlaces({{2, 10}, {2, 10}, {4, 11}});
  EXPECT_EQ(s.rtn, 2);
  EXPECT_EQ(s.fn, 0);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
}

TEST(ScorePlaces, RoomSwallowedByAnotherRoomsNodeIsAFalseNegative) {
  // Rooms 1 (3 keyframes) and 2 (2 keyframes) share node 7, which goes to room 1; room 3 has node 8.
  const PlaceScore s = ScorePlaces({{1, 7}, {1, 7}, {1, 7}, {2, 7}, {2, 7}, {3, 8}});
  EXPECT_EQ(s.tp, 2);
  EXPECT_EQ(s.fp, 0);
  EXPECT_EQ(s.fn, 1);
  EXPECT_DOUBLE_EQ(s.precision, 1.0);
  EXPECT_DOUBLE_EQ(s.recall, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.rr, (2.0 - 3.0) / 3.0);
  ASSERT_EQ(s.nodes.size(), 2u);
  EXPECT_EQ(s.nodes[0].room, 1u);
  EXPECT_EQ(s.nodes[0].room_keyframes, 3u);
  EXPECT_EQ(s.nodes[0].keyframes, 5u);
}

TEST(ScorePlaces, KeyframeWithoutPlaceStillMakesItsRoomVisited) {
  const PlaceScore s = ScorePlaces({{1, 4}, {2, 0}, {2, 0}});
  EXPECT_EQ(s.rtn, 2);
  EXPECT_EQ(s.ntn, 1);
  EXPECT_EQ(s.fn, 1);
}

TEST(ScorePlaces, FirstNodeOfARoomInArrivalOrderIsTheTruePositive) {
  // Node 9 reaches room 1 before node 3 does, although its id is higher.
  const PlaceScore s = ScorePlaces({{1, 9}, {1, 9}, {1, 3}, {1, 3}, {1, 3}});
  ASSERT_EQ(s.nodes.size(), 2u);
  EXPECT_EQ(s.nodes[0].place_id, 9u);
  EXPECT_TRUE(s.nodes[0].true_positive);
  EXPECT_EQ(s.nodes[1].place_id, 3u);
  EXPECT_FALSE(s.nodes[1].true_positive);
  EXPECT_EQ(s.tp, 1);
  EXPECT_EQ(s.fp, 1);
}

TEST(ScorePlaces, KeyframesOutsideRoomsAreIgnoredForAssignment) {
  // Node 5: three keyframes on door lines (room 0) and one in room 2, so it is room 2's node.
  const PlaceScore s = ScorePlaces({{0, 5}, {0, 5}, {0, 5}, {2, 5}});
  ASSERT_EQ(s.nodes.size(), 1u);
  EXPECT_EQ(s.nodes[0].room, 2u);
  EXPECT_EQ(s.tp, 1);
  EXPECT_EQ(s.rtn, 1);
}

TEST(ScorePlaces, NodeWithOnlyOutsideKeyframesIsAFalsePositive) {
  const PlaceScore s = ScorePlaces({{1, 1}, {0, 2}, {0, 2}});
  EXPECT_EQ(s.ntn, 2);
  EXPECT_EQ(s.tp, 1);
  EXPECT_EQ(s.fp, 1);
  EXPECT_EQ(s.tp + s.fp, s.ntn);
  EXPECT_DOUBLE_EQ(s.precision, 0.5);
  EXPECT_EQ(s.nodes[1].room, 0u);
}

TEST(ScorePlaces, TieGoesToTheLowerRoomLabel) {
  const PlaceScore s = ScorePlaces({{4, 1}, {4, 1}, {3, 1}, {3, 1}});
  ASSERT_EQ(s.nodes.size(), 1u);
  EXPECT_EQ(s.nodes[0].room, 3u);
  EXPECT_EQ(s.fn, 1);  // room 4 has no node of its own
}

TEST(ScorePlaces, EmptyInputScoresZeroWithoutDividingByZero) {
  const PlaceScore s = ScorePlaces({});
  EXPECT_EQ(s.ntn, 0);
  EXPECT_EQ(s.rtn, 0);
  EXPECT_DOUBLE_EQ(s.precision, 0.0);
  EXPECT_DOUBLE_EQ(s.recall, 0.0);
  EXPECT_DOUBLE_EQ(s.rr, 0.0);
}

}  // namespace
}  // namespace placegraph::eval
