#include "client/eval/pose_truth.h"

#include <gtest/gtest.h>

#include "client/eval/eval_test_data.h"

namespace placegraph::eval {
namespace {

core::KeyframeInfo At(uint64_t id, double x, double y) {
  core::KeyframeInfo k;
  k.robot_id = "robot-1";
  k.keyframe_id = id;
  k.pose = core::Pose::Planar(x, y, 0.0);
  return k;
}

TEST(TrueRoomsAtPoses, EachPoseGetsTheRoomItStandsIn) {
  testing::TempDir dir;
  auto world = LoadPlanWorld(testing::WriteTwoRoomPlan(dir.path()), 1);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  ASSERT_EQ(world->rooms.size(), 2u);
  const auto rooms = TrueRoomsAtPoses(*world, {At(1, 1.0, 1.0), At(2, 7.0, 3.0), At(3, 4.0, 2.0), At(4, 30.0, 30.0)});
  const uint32_t left = rooms.at({"robot-1", 1});
  const uint32_t right = rooms.at({"robot-1", 2});
  EXPECT_NE(left, 0u);
  EXPECT_NE(right, 0u);
  EXPECT_NE(left, right);
  EXPECT_NE(rooms.at({"robot-1", 3}), 0u);  // on the door line: the nearest room within 0.5 m
  EXPECT_EQ(rooms.at({"robot-1", 4}), 0u);  // outside the building
}

TEST(TrueRoomsAtPoses, NoSearchRadiusLeavesTheDoorLineOutsideRooms) {
  testing::TempDir dir;
  auto world = LoadPlanWorld(testing::WriteTwoRoomPlan(dir.path()), 1);
  ASSERT_TRUE(world.ok());
  EXPECT_EQ(TrueRoomsAtPoses(*world, {At(3, 4.0, 2.0)}, 0.0).at({"robot-1", 3}), 0u);
}

}  // namespace
}  // namespace placegraph::eval
