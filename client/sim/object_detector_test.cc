#include "client/sim/object_detector.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "client/sim/robot_simulator.h"
#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// Two 4 m x 4 m rooms side by side (free x in [0.5, 4.5] and [4.7, 8.7], y in [0.5, 4.5])
// split by a wall without a door.
OccupancyGrid TwoRooms() {
  OccupancyGrid grid = testing::SolidGrid(9.2, 5.0, 0.05);
  testing::CarveFree(grid, {0.5, 0.5}, {4.5, 4.5});
  testing::CarveFree(grid, {4.7, 0.5}, {8.7, 4.5});
  return grid;
}

DetectionOptions Perfect() {
  DetectionOptions o;
  o.miss_probability = 0.0;
  o.false_positives_per_frame = 0.0;
  o.confusion_probability = 0.0;
  o.bearing_noise_deg = 0.0;
  return o;
}

TEST(ObjectDetector, ObjectBehindAWallIsNeverDetected) {
  const OccupancyGrid grid = TwoRooms();
  const std::vector<PlacedObject> objects = {{56, {3.0, 2.5}, 1}, {72, {6.0, 2.5}, 2}};
  DetectionOptions options = Perfect();
  options.aperture_deg = 360.0;
  const ObjectDetector detector(grid, objects, options);
  Rng rng(1);
  for (double x = 0.8; x < 4.4; x += 0.3) {
    for (double y = 0.8; y < 4.4; y += 0.3) {
      const DetectorOutput out = detector.Detect({x, y}, 0.0, rng);
      ASSERT_EQ(out.object_ids.size(), out.detections.size());
      for (const uint32_t id : out.object_ids) EXPECT_EQ(id, 1u) << x << "," << y;
    }
  }
  // The near object is always in sight from its own room.
  EXPECT_EQ(detector.Detect({1.0, 1.0}, 0.0, rng).object_ids, std::vector<uint32_t>{1});
}

TEST(ObjectDetector, OnlyObjectsInsideTheApertureAndRangeAreDetected) {
  OccupancyGrid grid = testing::SolidGrid(20.0, 20.0, 0.05);
  testing::CarveFree(grid, {0.5, 0.5}, {19.5, 19.5});
  std::vector<PlacedObject> objects;
  Rng placement(3);
  for (int i = 0; i < 200; ++i) {
    objects.push_back({static_cast<uint16_t>(i % 80), {placement.Uniform(1.0, 19.0), placement.Uniform(1.0, 19.0)}, 1});
  }
  for (const double aperture : {90.0, 360.0}) {
    DetectionOptions options = Perfect();
    options.aperture_deg = aperture;
    const ObjectDetector detector(grid, objects, options);
    Rng rng(4);
    size_t seen = 0;
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector2d p(rng.Uniform(2.0, 18.0), rng.Uniform(2.0, 18.0));
      const double yaw = rng.Uniform(-std::numbers::pi, std::numbers::pi);
      const DetectorOutput out = detector.Detect(p, yaw, rng);
      size_t expected = 0;
      for (const PlacedObject& o : objects) {
        const Eigen::Vector2d d = o.position - p;
        const double bearing = AngleDifference(yaw, std::atan2(d.y(), d.x()));
        if (d.norm() <= options.max_range_m && std::abs(bearing) <= 0.5 * aperture * kDegree) ++expected;
      }
      ASSERT_EQ(out.detections.size(), expected) << "aperture " << aperture;
      for (size_t i = 0; i < out.detections.size(); ++i) {
        const PlacedObject& o = objects[out.object_ids[i] - 1];
        const Eigen::Vector2d d = o.position - p;
        EXPECT_LE(d.norm(), options.max_range_m);
        EXPECT_LE(std::abs(out.detections[i].bearing_rad), 0.5 * aperture * kDegree + 1e-6);
        EXPECT_NEAR(out.detections[i].bearing_rad, AngleDifference(yaw, std::atan2(d.y(), d.x())), 1e-5);
        EXPECT_EQ(out.detections[i].class_id, o.class_id);
        // Left of the axis is the left half of the image.
        EXPECT_EQ(out.detections[i].bearing_rad > 0, out.detections[i].bbox_cx < 0.5f);
      }
      seen += expected;
    }
    EXPECT_GT(seen, 50u);
  }
}

TEST(ObjectDetector, MissesFalsePositivesAndConfusionFollowTheirRates) {
  OccupancyGrid grid = testing::SolidGrid(10.0, 10.0, 0.05);
  testing::CarveFree(grid, {0.5, 0.5}, {9.5, 9.5});
  std::vector<PlacedObject> objects;
  for (int i = 0; i < 10; ++i) objects.push_back({41, {7.0, 1.0 + 0.8 * i}, 1});
  DetectionOptions options = Perfect();
  options.aperture_deg = 360.0;
  options.miss_probability = 0.3;
  options.false_positives_per_frame = 0.5;
  options.confusion_probability = 0.2;
  const ObjectDetector detector(grid, objects, options);
  Rng rng(9);
  int true_hits = 0, false_hits = 0, confused = 0;
  const int frames = 2000;
  for (int k = 0; k < frames; ++k) {
    const DetectorOutput out = detector.Detect({5.0, 5.0}, 0.0, rng);
    for (size_t i = 0; i < out.detections.size(); ++i) {
      const core::Detection& d = out.detections[i];
      EXPECT_GE(d.confidence, options.min_confidence);
      EXPECT_LT(d.confidence, 1.0f);
      EXPECT_LT(d.class_id, 80);
      if (out.object_ids[i] == 0) {
        ++false_hits;
        continue;
      }
      ++true_hits;
      confused += d.class_id != 41 ? 1 : 0;
    }
  }
  EXPECT_NEAR(true_hits / (10.0 * frames), 0.7, 0.02);
  EXPECT_NEAR(false_hits / static_cast<double>(frames), 0.5, 0.05);
  EXPECT_NEAR(confused / static_cast<double>(true_hits), 0.2, 0.02);
}

TEST(DetectionOptions, ValidateNamesTheBrokenRule) {
  DetectionOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.aperture_deg = 400.0;
  EXPECT_NE(o.Validate().message().find("aperture_deg"), std::string::npos);
  o = DetectionOptions{};
  o.miss_probability = -0.1;
  EXPECT_NE(o.Validate().message().find("miss_probability"), std::string::npos);
  o = DetectionOptions{};
  o.delay_keyframes = -1;
  EXPECT_NE(o.Validate().message().find("delay_keyframes"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
