#include "client/sim/loop_closure_detector.h"

#include <cmath>

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

LoopClosureOptions Certain() {
  LoopClosureOptions o;
  o.recall = 1.0;
  o.min_keyframe_gap = 5;
  o.cooldown_keyframes = 3;
  return o;
}

// Robot 0 drives east along y = 0 for `n` keyframes, 0.5 m apart, then the caller continues.
void DriveEast(LoopClosureDetector& detector, Rng& rng, int n) {
  for (int i = 0; i < n; ++i) {
    EXPECT_FALSE(detector.Observe(0, i + 1, 1, core::Pose::Planar(0.5 * i, 0, 0), rng)) << i;
  }
}

TEST(LoopClosureDetector, OwnRecentKeyframesAreNoLoop) {
  LoopClosureDetector detector(Certain());
  Rng rng(1);
  DriveEast(detector, rng, 20);  // each new keyframe is near the previous ones, but too recent
}

TEST(LoopClosureDetector, ComingBackMatchesTheNearestOldKeyframe) {
  LoopClosureDetector detector(Certain());
  Rng rng(1);
  DriveEast(detector, rng, 20);
  // Keyframe 21 comes back near keyframe 3 (at x = 1.0), facing the same way.
  const auto match = detector.Observe(0, 21, 1, core::Pose::Planar(1.1, 0.2, 0.1), rng);
  ASSERT_TRUE(match);
  EXPECT_EQ(match->robot, 0u);
  EXPECT_EQ(match->keyframe_id, 3u);
}

TEST(LoopClosureDetector, OtherRoomsOppositeHeadingsAndCooldownGiveNone) {
  LoopClosureDetector detector(Certain());
  Rng rng(1);
  DriveEast(detector, rng, 20);
  EXPECT_FALSE(detector.Observe(0, 21, 2, core::Pose::Planar(1.0, 0.0, 0.0), rng));     // another room
  EXPECT_FALSE(detector.Observe(0, 22, 1, core::Pose::Planar(1.0, 0.0, 3.1), rng));     // facing back
  EXPECT_TRUE(detector.Observe(0, 23, 1, core::Pose::Planar(2.0, 0.0, 0.0), rng));      // re-entry
  EXPECT_FALSE(detector.Observe(0, 24, 1, core::Pose::Planar(2.5, 0.0, 0.0), rng));     // cooling down
}

TEST(LoopClosureDetector, AnotherRobotsKeyframesMatchAtOnce) {
  LoopClosureDetector detector(Certain());
  Rng rng(1);
  DriveEast(detector, rng, 4);
  const auto match = detector.Observe(1, 1, 1, core::Pose::Planar(0.9, 0.0, 0.0), rng);
  ASSERT_TRUE(match);
  EXPECT_EQ(match->robot, 0u);
  EXPECT_EQ(match->keyframe_id, 3u);
}

TEST(LoopClosureDetector, RecallZeroReportsNothing) {
  LoopClosureOptions options = Certain();
  options.recall = 0.0;
  LoopClosureDetector detector(options);
  Rng rng(1);
  DriveEast(detector, rng, 20);
  EXPECT_FALSE(detector.Observe(1, 1, 1, core::Pose::Planar(1.0, 0.0, 0.0), rng));
}

TEST(RelativePose, IsTheCurrentPoseInTheMatchedFrame) {
  const core::Pose matched = core::Pose::Planar(1.0, 1.0, M_PI / 2);
  const core::Pose current = core::Pose::Planar(1.0, 2.0, M_PI / 2);
  const core::Pose relative = RelativePose(matched, current);
  EXPECT_NEAR(relative.translation.x(), 1.0, 1e-12);  // one metre ahead of the matched pose
  EXPECT_NEAR(relative.translation.y(), 0.0, 1e-12);
  EXPECT_NEAR(relative.yaw(), 0.0, 1e-12);
}

TEST(LoopClosureOptions, ValidateNamesTheBrokenRule) {
  LoopClosureOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.recall = 1.5;
  EXPECT_NE(o.Validate().message().find("recall"), std::string::npos);
  o = LoopClosureOptions{};
  o.match_radius_m = 0.0;
  EXPECT_NE(o.Validate().message().find("match_radius_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
