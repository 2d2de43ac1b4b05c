#include "client/eval/category_scorer.h"

#include <gtest/gtest.h>

namespace placegraph::eval {
namespace {

NodeVerdict Node(uint64_t place, uint32_t room, bool tp) {
  NodeVerdict n;
  n.place_id = place;
  n.room = room;
  n.true_positive = tp;
  return n;
}

TEST(ScoreCategories, OnlyTruePositivesOfRoomsWithACategoryAreJudged) {
  PlaceScore score;
  score.nodes = {Node(1, 1, true), Node(2, 1, false), Node(3, 2, true), Node(4, 3, true), Node(5, 9, true)};
  const std::map<uint64_t, std::string> guesses = {{1, "kitchen"}, {2, "kitchen"}, {3, "office"}, {4, ""}};
  const std::map<uint32_t, std::string> truth = {{1, "kitchen"}, {2, "lab"}, {3, "washroom"}};
  const CategoryScore s = ScoreCategories(score, guesses, truth);
  EXPECT_EQ(s.judged, 3) << "node 2 is a FP; room 9 has no category";
  EXPECT_EQ(s.right, 1);
  EXPECT_EQ(s.unknown, 1);
  EXPECT_DOUBLE_EQ(s.accuracy, 1.0 / 3.0);
}

TEST(ScoreCategories, NothingJudgedIsZeroNotNan) {
  EXPECT_EQ(ScoreCategories(PlaceScore{}, {}, {}).accuracy, 0.0);
}

}  // namespace
}  // namespace placegraph::eval
