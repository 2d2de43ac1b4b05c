#include "client/sim/run_category_vectors.h"

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

SimulationRun OneRobotInTwoRooms() {
  SimulationRun run;
  run.map_id = "m";
  run.truth.rooms = {RoomTruth{1, "room-1", RoomCategory::kKitchen}, RoomTruth{2, "room-2", RoomCategory::kLab}};
  RobotRun robot;
  robot.robot_id = "robot-1";
  for (uint64_t id = 1; id <= 3; ++id) {
    core::Keyframe k;
    k.map_id = "m";
    k.robot_id = "robot-1";
    k.keyframe_id = id;
    k.stamp_ns = static_cast<int64_t>(id) * 100;
    robot.events.push_back({k.stamp_ns, k});
    KeyframeTruth truth;
    truth.keyframe_id = id;
    truth.room_label = static_cast<uint32_t>(id - 1);  // keyframe 1 in no room
    robot.keyframes.push_back(truth);
  }
  run.robots.push_back(robot);
  return run;
}

TEST(DrawRunCategoryVectors, OneVectorPerKeyframeInARoomTheListNames) {
  const std::vector<std::string> names = {"office", "kitchen", "hall"};  // no lab
  Result<RunCategoryVectors> drawn = DrawRunCategoryVectors(OneRobotInTwoRooms(), names, {}, 7);
  ASSERT_TRUE(drawn.ok()) << drawn.status().ToString();
  ASSERT_EQ(drawn->vectors.size(), 1u) << "keyframe 1 is in no room, keyframe 3 in a lab";
  const core::CategoryVector& v = drawn->vectors.at({"robot-1", 2});
  EXPECT_EQ(v.map_id, "m");
  EXPECT_EQ(v.stamp_ns, 200);
  ASSERT_EQ(v.probabilities.size(), 3u);
  EXPECT_NEAR(v.probabilities[0] + v.probabilities[1] + v.probabilities[2], 1.0, 1e-6);
  EXPECT_EQ(drawn->truth.at({"robot-1", 2}), 1u);
}

TEST(DrawRunCategoryVectors, OptionsThatDoNotFitTheListAreRefused) {
  EXPECT_FALSE(DrawRunCategoryVectors(OneRobotInTwoRooms(), {"office", "kitchen"}, {}, 7).ok())
      << "a peak of 0.45 is no peak over two categories";
}

TEST(DrawRunCategoryVectors, SameSeedSameVectors) {
  const std::vector<std::string> names = {"office", "kitchen", "lab"};
  auto a = DrawRunCategoryVectors(OneRobotInTwoRooms(), names, {}, 7);
  auto b = DrawRunCategoryVectors(OneRobotInTwoRooms(), names, {}, 7);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->vectors.at({"robot-1", 3}).probabilities, b->vectors.at({"robot-1", 3}).probabilities);
}

}  // namespace
}  // namespace placegraph::sim
