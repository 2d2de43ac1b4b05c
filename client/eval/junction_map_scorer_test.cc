#include "client/eval/junction_map_scorer.h"

#include <gtest/gtest.h>

namespace placegraph::eval {
namespace {

using core::JunctionType;

JunctionPoint At(JunctionType type, double x, double y) { return {type, Eigen::Vector2d(x, y)}; }

TEST(ScoreJunctionMap, APerfectMapScoresOne) {
  const std::vector<JunctionPoint> truth = {At(JunctionType::kT, 0, 0), At(JunctionType::kL, 10, 0)};
  const auto score = ScoreJunctionMap({At(JunctionType::kL, 10.4, 0.3), At(JunctionType::kT, -0.5, 0.5)}, truth, {});
  ASSERT_TRUE(score.ok());
  EXPECT_EQ(score->matched, 2u);
  EXPECT_DOUBLE_EQ(score->precision, 1.0);
  EXPECT_DOUBLE_EQ(score->recall, 1.0);
  EXPECT_DOUBLE_EQ(score->type_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(score->typed_recall, 1.0);
  EXPECT_EQ(score->confusion[static_cast<size_t>(JunctionType::kT)][static_cast<size_t>(JunctionType::kT)], 1u);
}

TEST(ScoreJunctionMap, FartherThanTheRadiusIsSpuriousAndAMiss) {
  const auto score = ScoreJunctionMap({At(JunctionType::kT, 1.6, 0)}, {At(JunctionType::kT, 0, 0)}, {});
  ASSERT_TRUE(score.ok());
  EXPECT_EQ(score->matched, 0u);
  EXPECT_DOUBLE_EQ(score->precision, 0.0);
  EXPECT_DOUBLE_EQ(score->recall, 0.0);
  EXPECT_DOUBLE_EQ(score->type_accuracy, 0.0);

  JunctionMapScorerOptions wide;
  wide.match_radius_m = 2.0;
  EXPECT_EQ(ScoreJunctionMap({At(JunctionType::kT, 1.6, 0)}, {At(JunctionType::kT, 0, 0)}, wide)->matched, 1u);
}

TEST(ScoreJunctionMap, OneToOneNearestFirst) {
  // Two built junctions near one true one: the nearer takes it, the other is spurious.
  const std::vector<JunctionPoint> truth = {At(JunctionType::kCross, 0, 0)};
  const auto score = ScoreJunctionMap({At(JunctionType::kT, 1.0, 0), At(JunctionType::kCross, 0.2, 0)}, truth, {});
  ASSERT_TRUE(score.ok());
  EXPECT_EQ(score->matched, 1u);
  ASSERT_EQ(score->matches.size(), 1u);
  EXPECT_EQ(score->matches[0], (std::pair<size_t, size_t>{1, 0}));
  EXPECT_DOUBLE_EQ(score->precision, 0.5);
  EXPECT_DOUBLE_EQ(score->recall, 1.0);
  EXPECT_DOUBLE_EQ(score->type_accuracy, 1.0);
}

TEST(ScoreJunctionMap, GreedyNearestFirstIsNoOptimalAssignment) {
  // b0 lies between t0 and t1, nearer t1; b1 is in reach of t1 only. Nearest first takes
  // (b0, t1), so b1 stays unmatched and t0 is missed, as the rule says.
  const std::vector<JunctionPoint> truth = {At(JunctionType::kT, 0, 0), At(JunctionType::kT, 2, 0)};
  const auto score = ScoreJunctionMap({At(JunctionType::kT, 1.2, 0), At(JunctionType::kT, 3.0, 0)}, truth, {});
  ASSERT_TRUE(score.ok());
  EXPECT_EQ(score->matched, 1u);
  EXPECT_EQ(score->matches[0], (std::pair<size_t, size_t>{0, 1}));
  EXPECT_DOUBLE_EQ(score->recall, 0.5);
}

TEST(ScoreJunctionMap, TypesAreScoredOnTheMatchedPairs) {
  const std::vector<JunctionPoint> truth = {At(JunctionType::kT, 0, 0), At(JunctionType::kL, 10, 0),
                                            At(JunctionType::kEnd, 20, 0), At(JunctionType::kCross, 30, 0)};
  const auto score = ScoreJunctionMap(
      {At(JunctionType::kT, 0, 0), At(JunctionType::kT, 10, 0), At(JunctionType::kEnd, 20, 0), At(JunctionType::kL, 50, 0)},
      truth, {});
  ASSERT_TRUE(score.ok());
  EXPECT_EQ(score->matched, 3u);
  EXPECT_EQ(score->typed, 2u);
  EXPECT_DOUBLE_EQ(score->precision, 0.75);
  EXPECT_DOUBLE_EQ(score->recall, 0.75);
  EXPECT_DOUBLE_EQ(score->type_accuracy, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(score->typed_recall, 0.5);
  EXPECT_EQ(score->confusion[static_cast<size_t>(JunctionType::kL)][static_cast<size_t>(JunctionType::kT)], 1u);
}

TEST(ScoreJunctionMap, EmptyMapsScoreZeroAndABadRadiusIsRefused) {
  const auto empty = ScoreJunctionMap({}, {At(JunctionType::kT, 0, 0)}, {});
  ASSERT_TRUE(empty.ok());
  EXPECT_DOUBLE_EQ(empty->precision, 0.0);
  EXPECT_DOUBLE_EQ(empty->recall, 0.0);
  JunctionMapScorerOptions bad;
  bad.match_radius_m = 0.0;
  const auto refused = ScoreJunctionMap({}, {}, bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("match_radius_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::eval
