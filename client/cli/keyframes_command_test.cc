#include <gtest/gtest.h>

#include <numbers>

#include "client/cli/command_interface.h"
#include "client/cli/printed_reply.h"

namespace placegraph::cli {
namespace {

core::MapQueryReply TwoKeyframes() {
  core::MapQueryReply reply;
  core::KeyframeInfo first;
  first.robot_id = "r1";
  first.keyframe_id = 41;
  first.stamp_ns = 12'345'000'000;
  first.pose = core::Pose::Planar(1.5, -0.25, std::numbers::pi / 2);
  first.place_id = 3;
  first.landmarks = 120;
  first.detections = 4;
  core::KeyframeInfo second = first;
  second.keyframe_id = 42;
  second.pose = core::Pose::Planar(-10, 2, -std::numbers::pi / 4);
  second.tracking = core::TrackingState::kLost;
  second.place_id = 0;
  reply.keyframes = {first, second};
  return reply;
}

const std::vector<std::string> kArgs = {"--map", "lab", "--robot", "r1"};

TEST(KeyframesCommand, TableShowsPoseInDegreesAndNoPlaceAsDash) {
  EXPECT_EQ(PrintedReply(*CreateKeyframesCommand(), TwoKeyframes(), kArgs),
            "KEYFRAME  STAMP S       X      Y  YAW DEG  TRACKING  PLACE  LANDMARKS  DETECTIONS\n"
            "--------  -------  ------  -----  -------  --------  -----  ---------  ----------\n"
            "      41   12.345    1.50  -0.25     90.0  ok            3        120           4\n"
            "      42   12.345  -10.00   2.00    -45.0  lost          -        120           4\n");
}

TEST(KeyframesCommand, JsonHoldsIdsPoseTrackingAndCounts) {
  std::vector<std::string> args = kArgs;
  args.push_back("--json");
  const std::string json = PrintedReply(*CreateKeyframesCommand(), TwoKeyframes(), args);
  EXPECT_EQ(json.rfind(R"({"map_id":"lab","robot_id":"r1","keyframes":[{"keyframe_id":41,)", 0), 0u)
      << json;
  EXPECT_NE(json.find(R"("stamp_ns":12345000000,"x":1.5,"y":-0.25,"z":0,"yaw":1.57079)"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("yaw_deg":90,"tracking":"ok","place_id":3,"landmarks":120,)"
                      R"("detections":4})"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("keyframe_id":42,)"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("yaw_deg":-45,"tracking":"lost","place_id":0)"), std::string::npos)
      << json;
  EXPECT_EQ(json.substr(json.size() - 4), "}]}\n");
}

TEST(KeyframesCommand, NoKeyframesNamesTheRobotAndMap) {
  EXPECT_EQ(PrintedReply(*CreateKeyframesCommand(), {}, kArgs),
            "no keyframes stored for robot r1 in map lab\n");
}

TEST(KeyframesCommand, MapAndRobotAreRequired) {
  const auto command = CreateKeyframesCommand();
  options::Flags flags;
  DefineCommonFlags(&flags);
  command->DefineFlags(&flags);
  ASSERT_TRUE(flags.Parse({"--map", "lab"}).ok());
  EXPECT_EQ(command->CheckArguments(flags).message(), "keyframes needs --robot");
}

}  // namespace
}  // namespace placegraph::cli
