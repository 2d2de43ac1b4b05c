#include "service/mapping/localization/step_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "service/mapping/localization/localization_map_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;

ObservedSegment Full(double travelled) {
  ObservedSegment s;
  s.kind = SegmentKind::kFull;
  s.start_type = JunctionType::kT;
  s.end_type = JunctionType::kL;
  s.travelled_m = travelled;
  return s;
}

TEST(LengthFits, FullEdgeWithinTheGateFits) {
  const PathLocalizerOptions o;  // 2 m + 20 %: 6 m on a 20 m edge
  EXPECT_TRUE(LengthFits(Full(25.9), 20, o));
  EXPECT_FALSE(LengthFits(Full(26.1), 20, o));
  EXPECT_FALSE(LengthFits(Full(13.9), 20, o));
}

TEST(LengthFits, PartialSegmentFitsAnyLongerEdge) {
  ObservedSegment s = Full(3);
  s.kind = SegmentKind::kLastPartial;
  EXPECT_TRUE(LengthFits(s, 50, {}));
  s.travelled_m = 30;
  EXPECT_FALSE(LengthFits(s, 20, {}));
}

TEST(TurnFits, LeftTurnAtTheCornerFitsWithinTenDegrees) {
  const LocalizationMap map = fixture::Corner().Map();
  const double left = std::numbers::pi / 2;
  EXPECT_TRUE(TurnFits(map, 0, 2, left + 0.17, {}));
  EXPECT_FALSE(TurnFits(map, 0, 2, left + 0.18, {}));
  EXPECT_FALSE(TurnFits(map, 0, 2, -left, {}));
}

TEST(TurnFits, UTurnFitsEitherWayRound) {
  const LocalizationMap map = fixture::Corner().Map();
  EXPECT_TRUE(TurnFits(map, 0, 1, std::numbers::pi, {}));
  EXPECT_TRUE(TurnFits(map, 0, 1, -std::numbers::pi + 0.05, {}));
}

TEST(EvaluateStep, FullEdgeIsEdgeWeight) {
  const LocalizationMap map = fixture::Corner().Map();
  ObservedSegment s = Full(21);
  s.objects = {{5, 11.0}};
  const StepWeight w = EvaluateStep(map, s, 0, {});
  EXPECT_EQ(w.type_factor, 1.0);
  EXPECT_NEAR(w.d_alpha_m, 1.0, 1e-12);
  EXPECT_NEAR(w.object_product, std::exp(-0.005 * 1.0), 1e-12);
  EXPECT_NEAR(w.weight, std::exp(-0.1) + std::exp(-0.005), 1e-12);
}

TEST(EvaluateStep, FirstPartialSegmentComparesFromTheEstimatedStart) {
  const LocalizationMap map = fixture::Corner().Map();
  ObservedSegment s;
  s.kind = SegmentKind::kFirstPartial;
  s.end_type = JunctionType::kL;
  s.travelled_m = 15;  // started 5 m into the 20 m edge: the object at 12 m is 7 m ahead
  s.objects = {{5, 7.0}};
  const StepWeight w = EvaluateStep(map, s, 0, {});
  EXPECT_EQ(w.type_factor, 1.0);  // f_0 of the L reached
  EXPECT_NEAR(w.object_product, 1.0, 1e-12);
  EXPECT_NEAR(w.weight, 2.0, 1e-12);
}

TEST(EvaluateStep, ObjectsBehindAPartialStartAreNotExpected) {
  const LocalizationMap map = fixture::Corner().Map();
  ObservedSegment s;
  s.kind = SegmentKind::kFirstPartial;
  s.end_type = JunctionType::kL;
  s.travelled_m = 5;  // started at 15 m, past the object at 12 m
  EXPECT_NEAR(EvaluateStep(map, s, 0, {}).object_product, 1.0, 1e-12);
}

TEST(EvaluateStep, LastPartialSegmentExpectsOnlyTheObjectsPassed) {
  const LocalizationMap map = fixture::Corner().Map();
  ObservedSegment s = Full(10);
  s.kind = SegmentKind::kLastPartial;
  s.end_type = JunctionType::kNone;
  const StepWeight before = EvaluateStep(map, s, 0, {});
  EXPECT_EQ(before.d_alpha_m, 0.0);
  EXPECT_NEAR(before.object_product, 1.0, 1e-12);
  s.travelled_m = 13;
  EXPECT_NEAR(EvaluateStep(map, s, 0, {}).object_product, 0.8, 1e-12);  // the object at 12 m, missed
}

TEST(StepWeightBound, IsNeverBelowTheStepWeight) {
  const LocalizationMap map = fixture::Corner().Map();
  ObservedSegment s = Full(18);
  s.objects = {{5, 12.0}, {6, 3.0}};
  EXPECT_GE(StepWeightBound(map, s, 0, {}), EvaluateStep(map, s, 0, {}).weight);
}

TEST(ScorePath, DetectedFirstNodeIsEq3AndMissedIsEq1) {
  const LocalizationMap map = fixture::Corner().Map();
  ObservedPath detected;
  detected.first_node_detected = true;
  detected.segments = {Full(20)};
  detected.segments[0].objects = {{5, 12.0}};
  EXPECT_NEAR(ScorePath(map, detected, std::vector<uint32_t>{0}, {}), 1.0, 1e-12);
  ObservedPath missed;
  missed.segments.resize(2);
  missed.segments[0].kind = SegmentKind::kFirstPartial;
  missed.segments[0].end_type = JunctionType::kL;
  missed.segments[0].travelled_m = 5;
  missed.segments[1] = Full(10);
  missed.segments[1].start_type = JunctionType::kL;
  missed.segments[1].end_type = JunctionType::kEnd;
  missed.segments[1].objects = {{6, 4.0}};
  EXPECT_NEAR(ScorePath(map, missed, std::vector<uint32_t>{0, 2}, {}), 1.0, 1e-12);
}

}  // namespace
}  // namespace placegraph::mapping::localization
