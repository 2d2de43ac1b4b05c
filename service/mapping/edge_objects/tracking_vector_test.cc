#include "service/mapping/edge_objects/tracking_vector.h"

#include <cmath>

#include <gtest/gtest.h>

namespace placegraph::mapping::edge_objects {
namespace {

core::Detection Box(float cx, float cy) {
  core::Detection d;
  d.bbox_cx = cx;
  d.bbox_cy = cy;
  return d;
}

TEST(MakeTrackingVector, HoldsTheMotionInCentimetresAndDegreesAndTheBoxInPixels) {
  KeyframeMotion motion;
  motion.distance_m = 0.5;
  motion.rotation_rad = M_PI / 36;  // 5°
  const TrackingVector r = MakeTrackingVector(motion, Box(0.25, 0.5), Box(0.2, 0.55), {-10, 4});
  EXPECT_FLOAT_EQ(r[0], 50) << "r1 in cm";
  EXPECT_NEAR(r[1], 5, 1e-4) << "r2 in degrees";
  EXPECT_FLOAT_EQ(r[2], 160) << "r3: x_i of 640 px";
  EXPECT_FLOAT_EQ(r[3], 240) << "r4: y_i of 480 px";
  EXPECT_NEAR(r[4], -32, 1e-4) << "r5: Δx_i";
  EXPECT_NEAR(r[5], 24, 1e-4) << "r6: Δy_i";
  EXPECT_FLOAT_EQ(r[6], -10) << "r7: the previous displacement";
  EXPECT_FLOAT_EQ(r[7], 4);
}

TEST(MakeTrackingVector, AFirstDetectionHasNoPreviousDisplacement) {
  const TrackingVector r = MakeTrackingVector({}, Box(0.5, 0.5), Box(0.5, 0.5), Eigen::Vector2d::Zero());
  EXPECT_EQ(r[6], 0);
  EXPECT_EQ(r[7], 0);
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
