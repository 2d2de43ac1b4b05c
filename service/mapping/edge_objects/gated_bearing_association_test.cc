#include "service/mapping/edge_objects/gated_bearing_association.h"

#include <cmath>

#include <gtest/gtest.h>

namespace placegraph::mapping::edge_objects {
namespace {

SeenDetection Seen(const Eigen::Vector2d& camera, const Eigen::Vector2d& object) {
  const Eigen::Vector2d d = object - camera;
  const double bearing = std::atan2(d.y(), d.x());
  SeenDetection s;
  s.bearing_rad = bearing;
  s.detection.bearing_rad = static_cast<float>(bearing);
  s.ray = RayOf(camera, 0, bearing);
  return s;
}

TEST(GatedBearingAssociation, ATriangulatedTrackTakesTheDetectionAtItsPredictedBearing) {
  const Eigen::Vector2d near(4, 1), far(4, -1);
  TrackHead head;
  head.last = Seen({0, 0}, near);
  head.position = near;
  head.detections = 3;
  KeyframeMotion motion;
  motion.position = {0.5, 0};
  const std::vector<SeenDetection> detections = {Seen({0.5, 0}, far), Seen({0.5, 0}, near)};
  const auto pairs = GatedBearingAssociation(EdgeObjectOptions()).Associate({head}, {motion}, detections);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], std::make_pair(size_t{0}, size_t{1}));
}

TEST(GatedBearingAssociation, ADetectionOutsideTheGateStartsNoPair) {
  TrackHead head;
  head.last = Seen({0, 0}, {4, 1});
  head.position = Eigen::Vector2d(4, 1);
  KeyframeMotion motion;
  motion.position = {0.5, 0};
  const auto pairs = GatedBearingAssociation(EdgeObjectOptions()).Associate({head}, {motion}, {Seen({0.5, 0}, {3, 3})});
  EXPECT_TRUE(pairs.empty());
}

TEST(GatedBearingAssociation, AOneDetectionTrackRefusesRaysThatDiverge) {
  TrackHead head;
  head.last = Seen({0, 0}, {4, 1});  // ray at about 14°
  KeyframeMotion motion;
  motion.position = {0.5, 0};
  SeenDetection diverging = Seen({0.5, 0}, {4, 1});
  diverging.ray.direction_rad = head.last.ray.direction_rad - 0.05;  // turned right: meets behind
  const auto pairs = GatedBearingAssociation(EdgeObjectOptions()).Associate({head}, {motion}, {diverging});
  EXPECT_TRUE(pairs.empty());
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
