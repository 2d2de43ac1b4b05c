#include "client/eval/edge_object_scorer.h"

#include <gtest/gtest.h>

namespace placegraph::eval {
namespace {

using mapping::edge_objects::TrackedObject;

TEST(ScoreLinks, ALinkAcrossTwoObjectsIsWrongAndAMissedOneCostsRecall) {
  // Keyframes 1..3 see object 7 (index 0) and object 8 (index 1).
  const DetectionTruth truth = {{{"r", 1}, {7, 8}}, {{"r", 2}, {7, 8}}, {{"r", 3}, {7, 8}}};
  TrackedObject good, swapped;
  good.members = {{1, 0}, {2, 0}, {3, 0}};  // two right links
  swapped.members = {{1, 1}, {2, 0}};       // object 8 then 7: wrong
  const LinkScore s = ScoreLinks({{"r", good}, {"r", swapped}}, truth, 2);
  EXPECT_EQ(s.links, 3u);
  EXPECT_EQ(s.correct, 2u);
  EXPECT_EQ(s.true_links, 4u) << "two per object";
  EXPECT_NEAR(s.precision, 2.0 / 3, 1e-12);
  EXPECT_NEAR(s.recall, 0.5, 1e-12);
}

TEST(ScorePositions, EachTrueObjectMatchesOnceAndOnlyItsClass) {
  const std::vector<PlacedPoint> truth = {{1, {0, 0}}, {2, {5, 0}}};
  const std::vector<PlacedPoint> stored = {{1, {0.3, 0}}, {1, {0.1, 0}}, {1, {5, 0}}};
  const PositionScore s = ScorePositions(stored, truth, 1.0);
  EXPECT_EQ(s.objects, 3u);
  EXPECT_EQ(s.matched, 1u) << "the nearer of the two; the third is of another class";
  EXPECT_NEAR(s.median_error_m, 0.1, 1e-12);
  EXPECT_NEAR(s.precision, 1.0 / 3, 1e-12);
}

}  // namespace
}  // namespace placegraph::eval
