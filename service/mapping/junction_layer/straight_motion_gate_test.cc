#include "service/mapping/junction_layer/straight_motion_gate.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::mapping::junction_layer {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(StraightMotionGate, TheFirstPoseHasNoWindowAndIsGatedOut) {
  StraightMotionGate gate({});
  EXPECT_FALSE(gate.Add({0, 0}, 0));
  EXPECT_TRUE(gate.Add({0.5, 0}, 0));
}

TEST(StraightMotionGate, AStraightCorridorRunStaysOpen) {
  StraightMotionGate gate({});
  gate.Add({0, 0}, 0);
  for (int i = 1; i <= 20; ++i) EXPECT_TRUE(gate.Add({0.5 * i, 0}, 0)) << "pose " << i;
}

TEST(StraightMotionGate, ATurnClosesItUntilTheRobotHasDrivenTheWindowStraight) {
  StraightMotionGateOptions options;  // 1.5 m window, 20°
  StraightMotionGate gate(options);
  for (int i = 0; i <= 4; ++i) gate.Add({0.5 * i, 0}, 0);
  // Turning 90° on the spot at (2, 0), as simulated robots do at a corner, in 15° keyframes.
  EXPECT_TRUE(gate.Add({2, 0}, 15 * kDeg)) << "15° is within the 20° bound";
  EXPECT_FALSE(gate.Add({2, 0}, 30 * kDeg));
  EXPECT_FALSE(gate.Add({2, 0}, 90 * kDeg));
  // Then north: gated out while a pose from before the turn is still within 1.5 m of travel back.
  EXPECT_FALSE(gate.Add({2, 0.5}, 90 * kDeg));
  EXPECT_FALSE(gate.Add({2, 1.0}, 90 * kDeg));
  EXPECT_TRUE(gate.Add({2, 1.5}, 90 * kDeg)) << "1.5 m driven straight since the turn";
}

TEST(StraightMotionGate, SlowDriftBelowTheThresholdStaysOpen) {
  StraightMotionGate gate({});
  gate.Add({0, 0}, 0);
  for (int i = 1; i <= 10; ++i) EXPECT_TRUE(gate.Add({0.5 * i, 0}, 2.0 * i * kDeg)) << "6° over the 1.5 m window";
}

TEST(StraightMotionGate, HeadingsAcrossPlusMinusPiAreClose) {
  StraightMotionGate gate({});
  gate.Add({0, 0}, std::numbers::pi - 0.05);
  EXPECT_TRUE(gate.Add({-0.5, 0}, -std::numbers::pi + 0.05));
}

TEST(StraightMotionGateOptions, ValidateNamesTheBrokenRule) {
  EXPECT_TRUE(StraightMotionGateOptions{}.Validate().ok());
  EXPECT_EQ(StraightMotionGateOptions{.window_m = 0}.Validate().message(), "window_m must be > 0");
  EXPECT_EQ(StraightMotionGateOptions{.max_heading_change_deg = 180}.Validate().message(),
            "max_heading_change_deg must be in (0, 180)");
}

}  // namespace
}  // namespace placegraph::mapping::junction_layer
