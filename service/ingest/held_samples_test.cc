#include "service/ingest/held_samples.h"

#include <gtest/gtest.h>

namespace placegraph::ingest {
namespace {

HeldSample Held(const std::string& robot, uint64_t keyframe_id, int64_t since_ns) {
  core::DetectionSet d;
  d.map_id = "m";
  d.robot_id = robot;
  d.keyframe_id = keyframe_id;
  return {"m", robot, keyframe_id, since_ns, d};
}

TEST(HeldSamples, TakesARobotsSamplesUpToAKeyframeInKeyframeOrder) {
  HeldSamples held({});
  ASSERT_TRUE(held.Hold(Held("r1", 3, 0)));
  ASSERT_TRUE(held.Hold(Held("r1", 1, 0)));
  ASSERT_TRUE(held.Hold(Held("r2", 1, 0)));
  std::vector<HeldSample> taken = held.TakeUpTo("m", "r1", 2);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].keyframe_id, 1u);
  EXPECT_EQ(held.size(), 2u);
}

TEST(HeldSamples, RefusesBeyondTheRobotsShareAndTheTotal) {
  HeldSamples held({.samples = 3, .samples_per_robot = 2});
  EXPECT_TRUE(held.Hold(Held("r1", 1, 0)));
  EXPECT_TRUE(held.Hold(Held("r1", 2, 0)));
  EXPECT_FALSE(held.Hold(Held("r1", 3, 0)));
  EXPECT_TRUE(held.Hold(Held("r2", 1, 0)));
  EXPECT_FALSE(held.Hold(Held("r3", 1, 0)));
  held.TakeUpTo("m", "r1", 1);
  EXPECT_TRUE(held.Hold(Held("r1", 3, 0)));  // its share is free again
}

TEST(HeldSamples, RefusesBeyondTheRobotsBytes) {
  HeldSamples held({.bytes_per_robot = 64 << 10});
  HeldSample big = Held("r1", 1, 0);
  core::Scan scan;
  scan.map_id = "m";
  scan.robot_id = "r1";
  scan.ranges_m.assign(4096, 1.f);
  scan.qualities.assign(4096, 1.f);
  big.payload = scan;
  EXPECT_TRUE(held.Hold(big));   // 32 KiB
  EXPECT_FALSE(held.Hold(big));  // a second would pass 64 KiB
  EXPECT_TRUE(held.Hold(Held("r1", 2, 0)));
}

TEST(HeldSamples, ASampleCountsAgainstItsSenderNotTheRobotItWaitsFor) {
  HeldSamples held({.samples_per_robot = 1});
  core::LoopClosure closure;
  closure.map_id = "m";
  closure.robot_id = "sender";
  EXPECT_TRUE(held.Hold({"m", "other", 5, 0, closure}));
  EXPECT_FALSE(held.Hold({"m", "other", 6, 0, closure}));
  EXPECT_TRUE(held.Hold(Held("other", 1, 0)));
}

TEST(HeldSamples, GivesUpWhatWaitedTooLong) {
  HeldSamples held({});
  held.Hold(Held("r1", 1, 100));
  held.Hold(Held("r1", 2, 500));
  const auto silent = [](const std::string&, const std::string& robot) { return robot == "r1"; };
  EXPECT_TRUE(held.TakeHeldBefore(200, [](const std::string&, const std::string&) { return false; }).empty());
  EXPECT_EQ(held.TakeHeldBefore(200, silent).size(), 1u);
  EXPECT_EQ(held.size(), 1u);
  EXPECT_NE(held.FindDetections("m", "r1", 2), nullptr);
  EXPECT_EQ(held.FindDetections("m", "r1", 1), nullptr);
}

}  // namespace
}  // namespace placegraph::ingest
