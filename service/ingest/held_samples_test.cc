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
  ASSERT_TRUE(held.Hold(Held("r1", 3, 0)).held);
  ASSERT_TRUE(held.Hold(Held("r1", 1, 0)).held);
  ASSERT_TRUE(held.Hold(Held("r2", 1, 0)).held);
  std::vector<HeldSample> taken = held.TakeUpTo("m", "r1", 2);
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].keyframe_id, 1u);
  EXPECT_EQ(held.size(), 2u);
}

TEST(HeldSamples, ARobotBeyondItsShareReleasesItsOwnOldest) {
  HeldSamples held({.samples = 3, .samples_per_robot = 2});
  EXPECT_TRUE(held.Hold(Held("r1", 1, 0)).released.empty());
  EXPECT_TRUE(held.Hold(Held("r1", 2, 0)).released.empty());
  HoldOutcome third = held.Hold(Held("r1", 3, 0));
  EXPECT_TRUE(third.held);
  ASSERT_EQ(third.released.size(), 1u);
  EXPECT_EQ(third.released[0].keyframe_id, 1u);
  EXPECT_TRUE(held.Hold(Held("r2", 1, 0)).released.empty());
  EXPECT_EQ(held.size(), 3u);
}

TEST(HeldSamples, AFullTotalReleasesTheHeaviestSendersOldestNotTheNewcomers) {
  HeldSamples held({.samples = 4, .samples_per_robot = 3});
  for (uint64_t k = 1; k <= 3; ++k) held.Hold(Held("flood", k, 0));
  held.Hold(Held("r2", 1, 0));
  HoldOutcome outcome = held.Hold(Held("r2", 2, 0));
  EXPECT_TRUE(outcome.held);
  ASSERT_EQ(outcome.released.size(), 1u);
  EXPECT_EQ(outcome.released[0].robot_id, "flood");
  EXPECT_EQ(outcome.released[0].keyframe_id, 1u);
  EXPECT_NE(held.FindDetections("m", "r2", 1), nullptr);
  EXPECT_NE(held.FindDetections("m", "r2", 2), nullptr);
}

TEST(HeldSamples, ReleasesByBytesAndRefusesASampleBeyondTheRobotsBytesAlone) {
  HeldSamples held({.bytes_per_robot = 64 << 10});
  HeldSample big = Held("r1", 1, 0);
  core::Scan scan;
  scan.map_id = "m";
  scan.robot_id = "r1";
  scan.ranges_m.assign(4096, 1.f);
  scan.qualities.assign(4096, 1.f);
  big.payload = scan;
  EXPECT_TRUE(held.Hold(big).released.empty());  // 32 KiB
  HoldOutcome second = held.Hold(big);           // two would pass 64 KiB
  EXPECT_TRUE(second.held);
  EXPECT_EQ(second.released.size(), 1u);
  scan.ranges_m.assign(16384, 1.f);
  scan.qualities.assign(16384, 1.f);
  big.payload = scan;
  HoldOutcome huge = held.Hold(big);  // 128 KiB alone
  EXPECT_FALSE(huge.held);
  EXPECT_TRUE(huge.released.empty());
  EXPECT_EQ(held.size(), 1u);
}

TEST(HeldSamples, ASampleCountsAgainstItsSenderNotTheRobotItWaitsFor) {
  HeldSamples held({.samples_per_robot = 1});
  core::LoopClosure closure;
  closure.map_id = "m";
  closure.robot_id = "sender";
  EXPECT_TRUE(held.Hold({"m", "other", 5, 0, closure}).released.empty());
  EXPECT_EQ(held.Hold({"m", "other", 6, 0, closure}).released.size(), 1u);
  EXPECT_TRUE(held.Hold(Held("other", 1, 0)).released.empty());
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
