#include "service/mapping/edge_objects/object_tracker.h"

#include <gtest/gtest.h>

#include "service/mapping/edge_objects/gated_bearing_association.h"
#include "service/mapping/edge_objects/test_scene.h"

namespace placegraph::mapping::edge_objects {
namespace {

using testing::SceneObject;
using testing::SeenFrom;

// Drives from x = 0 to x = 10 along y = 0 and returns every track that ended.
std::vector<TrackedObject> DrivePast(const std::vector<SceneObject>& objects, const EdgeObjectOptions& options) {
  GatedBearingAssociation association(options);
  ObjectTracker tracker(options, &association);
  std::vector<TrackedObject> ended;
  for (uint64_t k = 1; k <= 21; ++k) {
    const Eigen::Vector2d at(0.5 * (k - 1), 0);
    for (TrackedObject& t : tracker.AddKeyframe(k, at, 0, SeenFrom(at, 0, objects))) ended.push_back(t);
  }
  for (TrackedObject& t : tracker.Finish()) ended.push_back(t);
  return ended;
}

TEST(ObjectTracker, TwoObjectsOfOneClassOnEitherSideMakeTwoTracksAtTheirPositions) {
  const std::vector<SceneObject> doors = {{1, {6, 1.5}}, {1, {6.5, -1.5}}};
  const std::vector<TrackedObject> tracks = DrivePast(doors, EdgeObjectOptions());
  ASSERT_EQ(tracks.size(), 2u);
  for (const TrackedObject& t : tracks) {
    ASSERT_TRUE(t.position.has_value());
    const double to_first = (*t.position - doors[0].position).norm();
    const double to_second = (*t.position - doors[1].position).norm();
    EXPECT_LT(std::min(to_first, to_second), 1e-6) << "exact bearings meet at the object";
    EXPECT_GE(t.members.size(), 5u);
  }
}

TEST(ObjectTracker, ObjectsOfDifferentClassesAreNeverOneTrack) {
  const std::vector<SceneObject> objects = {{1, {5, 1}}, {2, {5, 1.05}}};
  const std::vector<TrackedObject> tracks = DrivePast(objects, EdgeObjectOptions());
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_NE(tracks[0].class_id, tracks[1].class_id);
}

TEST(ObjectTracker, ALoneDetectionIsATrackWithoutPosition) {
  EdgeObjectOptions options;
  GatedBearingAssociation association(options);
  ObjectTracker tracker(options, &association);
  tracker.AddKeyframe(1, {0, 0}, 0, testing::SeenFrom({0, 0}, 0, {{3, {3, 1}}}));
  EXPECT_EQ(tracker.oldest_open_keyframe(), 1u);
  std::vector<TrackedObject> ended;
  for (uint64_t k = 2; k <= 5; ++k) {
    for (TrackedObject& t : tracker.AddKeyframe(k, {0.5 * k, 0}, 0, {})) ended.push_back(t);
  }
  ASSERT_EQ(ended.size(), 1u) << "ended after max_gap_keyframes without it";
  EXPECT_FALSE(ended[0].position.has_value()) << "one bearing gives no position";
  EXPECT_FALSE(tracker.oldest_open_keyframe().has_value());
}

TEST(ObjectTracker, ATurnOfMoreThanTenDegreesEndsTheTrack) {
  EdgeObjectOptions options;
  GatedBearingAssociation association(options);
  ObjectTracker tracker(options, &association);
  const std::vector<SceneObject> plant = {{5, {4, 2}}};
  tracker.AddKeyframe(1, {0, 0}, 0, SeenFrom({0, 0}, 0, plant));
  tracker.AddKeyframe(2, {0, 0}, 0.35, SeenFrom({0, 0}, 0.35, plant));  // 20° on the spot
  const std::vector<TrackedObject> ended = tracker.Finish();
  EXPECT_EQ(ended.size(), 2u) << "r2 over 10°: the two captures are not associated";
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
