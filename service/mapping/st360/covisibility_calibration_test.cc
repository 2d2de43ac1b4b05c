#include "service/mapping/st360/covisibility_calibration.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

TEST(CovisibilityCalibration, StartsAsATrackerThatMissesNothing) {
  CovisibilityCalibration c{CalibrationOptions{}};
  EXPECT_DOUBLE_EQ(c.same_spot_ratio(), 1.0);
  EXPECT_DOUBLE_EQ(c.Normalize(0.6), 0.6);
}

TEST(CovisibilityCalibration, LearnsFromKeyframesTakenOnTheSpot) {
  CovisibilityCalibration c{CalibrationOptions{}};
  for (int i = 0; i < 200; ++i) c.Observe(0.7, 0.0);
  EXPECT_NEAR(c.same_spot_ratio(), 0.7, 1e-3);
  EXPECT_NEAR(c.Normalize(0.35), 0.5, 1e-3);
  EXPECT_DOUBLE_EQ(c.Normalize(0.9), 1.0) << "never above 1";
}

TEST(CovisibilityCalibration, IgnoresKeyframesThatMoved) {
  CovisibilityCalibration c{CalibrationOptions{}};
  for (int i = 0; i < 200; ++i) c.Observe(0.2, 0.5);
  EXPECT_DOUBLE_EQ(c.same_spot_ratio(), 1.0);
}

TEST(CovisibilityCalibration, NeverFallsBelowItsFloor) {
  CovisibilityCalibration c{CalibrationOptions{}};
  for (int i = 0; i < 500; ++i) c.Observe(0.0, 0.0);
  EXPECT_DOUBLE_EQ(c.same_spot_ratio(), CalibrationOptions{}.min_same_spot_ratio);
}

TEST(CovisibilityCalibration, OffLeavesRatiosAlone) {
  CalibrationOptions o;
  o.enabled = false;
  CovisibilityCalibration c{o};
  for (int i = 0; i < 200; ++i) c.Observe(0.5, 0.0);
  EXPECT_DOUBLE_EQ(c.Normalize(0.4), 0.4);
}

}  // namespace
}  // namespace placegraph::mapping::st360
