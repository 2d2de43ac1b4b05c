#include "service/mapping/edge_objects/bearing_triangulation.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace placegraph::mapping::edge_objects {
namespace {

constexpr double kDegree = M_PI / 180;

// The bearing an object at `object` has from a camera at `position` heading `yaw`.
double BearingTo(const Eigen::Vector2d& position, double yaw, const Eigen::Vector2d& object) {
  const Eigen::Vector2d d = object - position;
  return std::remainder(std::atan2(d.y(), d.x()) - yaw, 2 * M_PI);
}

TEST(BearingFromImageX, TheCentreIsOnTheAxisAndTheEdgesAtHalfTheAperture) {
  EXPECT_NEAR(BearingFromImageX(0.5, 90 * kDegree), 0, 1e-12);
  EXPECT_NEAR(BearingFromImageX(0.0, 90 * kDegree), 45 * kDegree, 1e-12) << "the left edge: left positive";
  EXPECT_NEAR(BearingFromImageX(1.0, 90 * kDegree), -45 * kDegree, 1e-12);
}

TEST(TriangulateBearings, TwoBearingsOfAMovingCameraMeetAtTheObject) {
  // The paper's fire extinguisher (Fig. 6): about 3.95 m ahead, 0.62 m to the left of pose A.
  const Eigen::Vector2d object(3.95, 0.62);
  const Eigen::Vector2d a(0, 0), b(0.5, 0);
  const auto o = TriangulateBearings(RayOf(a, 0, BearingTo(a, 0, object)), RayOf(b, 0, BearingTo(b, 0, object)),
                                     1 * kDegree);
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR((*o - object).norm(), 0, 1e-9);
}

TEST(TriangulateBearings, ParallelRaysGiveNoPosition) {
  EXPECT_FALSE(TriangulateBearings(RayOf({0, 0}, 0, 0), RayOf({0.5, 0}, 0, 0), 1 * kDegree).has_value());
}

TEST(TriangulateBearings, RaysMeetingBehindTheCamerasGiveNoPosition) {
  // Diverging rays: their lines cross behind both cameras.
  EXPECT_FALSE(TriangulateBearings(RayOf({0, 0}, 0, 0.5), RayOf({0.5, 0}, 0, 0.3), 1 * kDegree).has_value());
}

TEST(IntersectRays, ManyRaysOfAStraightPassRecoverTheObject) {
  const Eigen::Vector2d object(4.0, -1.5);
  std::vector<CameraRay> rays;
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector2d p(0.5 * k, 0.05 * k);
    rays.push_back(RayOf(p, 0.02, BearingTo(p, 0.02, object)));
  }
  const auto o = IntersectRays(rays, 2 * kDegree);
  ASSERT_TRUE(o.has_value());
  EXPECT_NEAR((*o - object).norm(), 0, 1e-9);
}

TEST(IntersectRays, OneRayIsNotEnough) {
  const std::vector<CameraRay> rays = {RayOf({0, 0}, 0, 0.2)};
  EXPECT_FALSE(IntersectRays(rays, 1 * kDegree).has_value());
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
