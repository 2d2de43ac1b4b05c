#include "client/render/live_layer.h"

#include <gtest/gtest.h>

namespace placegraph::render {
namespace {

core::KeyframeInfo Keyframe(std::string robot, uint64_t id, double x, uint64_t place,
                            core::TrackingState tracking = core::TrackingState::kOk) {
  core::KeyframeInfo k;
  k.robot_id = std::move(robot);
  k.keyframe_id = id;
  k.pose = core::Pose::Planar(x, 2.0, 0.0);
  k.tracking = tracking;
  k.place_id = place;
  return k;
}

core::PlaceInfo Place(uint64_t id, uint64_t merged_into, std::vector<uint64_t> neighbours) {
  core::PlaceInfo p;
  p.place_id = id;
  p.merged_into_id = merged_into;
  p.neighbours = std::move(neighbours);
  return p;
}

TEST(MakeLiveLayer, KeyframesOfMergedPlacesTakeTheLivePlace) {
  const LiveLayer layer = MakeLiveLayer({Keyframe("r1", 1, 0.0, 3), Keyframe("r1", 2, 1.0, 4)},
                                        {Place(3, 5, {}), Place(5, 0, {}), Place(4, 0, {})});
  ASSERT_EQ(layer.keyframes.size(), 2u);
  EXPECT_EQ(layer.keyframes[0].place_id, 5u);  // 3 was merged into 5
  EXPECT_EQ(layer.keyframes[1].place_id, 4u);
  EXPECT_EQ(layer.live_places, 2u);
}

TEST(MakeLiveLayer, KeyframesComeInTrackOrderWithTheirPoses) {
  const LiveLayer layer = MakeLiveLayer(
      {Keyframe("r2", 1, 5.0, 0), Keyframe("r1", 7, 2.0, 0), Keyframe("r1", 3, 1.0, 0, core::TrackingState::kRelocalized)},
      {});
  ASSERT_EQ(layer.keyframes.size(), 3u);
  EXPECT_EQ(layer.keyframes[0].robot_id, "r1");
  EXPECT_DOUBLE_EQ(layer.keyframes[0].position.x(), 1.0);
  EXPECT_TRUE(layer.keyframes[0].relocalized);
  EXPECT_DOUBLE_EQ(layer.keyframes[1].position.x(), 2.0);
  EXPECT_EQ(layer.keyframes[2].robot_id, "r2");
  EXPECT_DOUBLE_EQ(layer.keyframes[2].position.y(), 2.0);
}

TEST(MakeLiveLayer, EdgesJoinLivePlacesOnceAndDropSelfLoops) {
  // 1 - 2 listed from both sides; 1 - 3 where 3 was merged into 2; 2 - 3 becomes 2 - 2.
  const LiveLayer layer = MakeLiveLayer({}, {Place(1, 0, {2, 3}), Place(2, 0, {1, 3}), Place(3, 2, {1, 2})});
  EXPECT_EQ(layer.edges, (std::vector<std::pair<uint64_t, uint64_t>>{{1, 2}}));
}

TEST(MakeLiveLayer, AMergeCycleEnds) {
  const LiveLayer layer = MakeLiveLayer({Keyframe("r1", 1, 0.0, 1)}, {Place(1, 2, {}), Place(2, 1, {})});
  ASSERT_EQ(layer.keyframes.size(), 1u);
  EXPECT_NE(layer.keyframes[0].place_id, 0u);
}

}  // namespace
}  // namespace placegraph::render
