#include "service/mapping/st360/keyframe_store.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

core::Keyframe KeyframeSeeing(uint64_t id, std::vector<uint64_t> landmarks) {
  core::Keyframe k;
  k.robot_id = "r1";
  k.keyframe_id = id;
  k.landmark_ids = std::move(landmarks);
  return k;
}

TEST(KeyframeStore, AKeyframeAddedAfterAReleaseHoldsOnlyItsOwnLandmarksSortedOnce) {
  KeyframeStore store;
  const uint32_t robot = store.RobotIndex("r1");
  const uint32_t first = store.Add(robot, KeyframeSeeing(1, {9, 4, 7, 4, 1}));
  EXPECT_EQ(store[first].landmarks, (std::vector<uint64_t>{1, 4, 7, 9}));
  store.ReleaseLandmarks(first);
  EXPECT_TRUE(store[first].landmarks.empty());
  // The released buffer is reused: nothing of keyframe 1 may show through.
  const uint32_t second = store.Add(robot, KeyframeSeeing(2, {3, 2, 3}));
  EXPECT_EQ(store[second].landmarks, (std::vector<uint64_t>{2, 3}));
  const uint32_t third = store.Add(robot, KeyframeSeeing(3, {5}));
  EXPECT_EQ(store[third].landmarks, (std::vector<uint64_t>{5}));
  EXPECT_EQ(store.Find(robot, 2), second);
}

}  // namespace
}  // namespace placegraph::mapping::st360
