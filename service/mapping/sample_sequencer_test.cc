#include "service/mapping/sample_sequencer.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace placegraph::mapping {
namespace {

using Sample = SampleSequencer::Sample;

core::Keyframe Kf(const std::string& robot, uint64_t id, int64_t stamp_ms) {
  core::Keyframe k;
  k.map_id = "m";
  k.robot_id = robot;
  k.keyframe_id = id;
  k.stamp_ns = stamp_ms * 1'000'000;
  return k;
}
core::DetectionSet Det(const std::string& robot, uint64_t id) {
  core::DetectionSet d;
  d.map_id = "m";
  d.robot_id = robot;
  d.keyframe_id = id;
  return d;
}
core::Scan Scan(const std::string& robot, uint64_t id) {
  core::Scan s;
  s.map_id = "m";
  s.robot_id = robot;
  s.scan_id = id;
  s.keyframe_id = id;
  return s;
}

// "K robot id", "D robot id", "S robot id", "L robot id": what the segmenter is handed, in order.
std::string Name(const Sample& s) {
  if (auto* k = std::get_if<core::Keyframe>(&s)) return "K " + k->robot_id + " " + std::to_string(k->keyframe_id);
  if (auto* d = std::get_if<core::DetectionSet>(&s)) return "D " + d->robot_id + " " + std::to_string(d->keyframe_id);
  if (auto* c = std::get_if<core::Scan>(&s)) return "S " + c->robot_id + " " + std::to_string(c->keyframe_id);
  if (auto* v = std::get_if<core::CategoryVector>(&s)) return "V " + v->robot_id + " " + std::to_string(v->keyframe_id);
  const auto& l = std::get<core::LoopClosure>(s);
  return "L " + l.robot_id + " " + std::to_string(l.keyframe_id);
}

// The rules without the start-up wait (its own test below).
SampleSequencerOptions Started() {
  SampleSequencerOptions options;
  options.startup_ns = 0;
  return options;
}

std::vector<std::string> Feed(SampleSequencer& sequencer, const std::vector<Sample>& samples, bool drain = true) {
  std::vector<std::string> order;
  for (const Sample& s : samples) {
    for (const Sample& out : sequencer.Add(s)) order.push_back(Name(out));
  }
  if (drain) {
    for (const Sample& out : sequencer.Drain()) order.push_back(Name(out));
  }
  return order;
}

TEST(SampleSequencer, AKeyframeGoesOnceItsDetectionsAndScanHaveComeFollowedByThem) {
  SampleSequencer sequencer(Started());
  EXPECT_TRUE(sequencer.Add(Kf("a", 1, 0)).empty());
  EXPECT_TRUE(sequencer.Add(Scan("a", 1)).empty());
  std::vector<std::string> out;
  for (const Sample& s : sequencer.Add(Det("a", 1))) out.push_back(Name(s));
  EXPECT_EQ(out, (std::vector<std::string>{"K a 1", "D a 1", "S a 1"}));
  // Later detections of a released keyframe go at once.
  out.clear();
  for (const Sample& s : sequencer.Add(Det("a", 1))) out.push_back(Name(s));
  EXPECT_EQ(out, (std::vector<std::string>{"D a 1"}));
}

core::CategoryVector Vec(const std::string& robot, uint64_t id) {
  core::CategoryVector v;
  v.map_id = "m";
  v.robot_id = robot;
  v.keyframe_id = id;
  v.probabilities = {1.f};
  return v;
}

TEST(SampleSequencer, ACategoryVectorGoesAfterItsKeyframeWhichDoesNotWaitForIt) {
  SampleSequencer sequencer(Started());
  EXPECT_TRUE(sequencer.Add(Vec("a", 1)).empty()) << "held for its keyframe";
  EXPECT_TRUE(sequencer.Add(Kf("a", 1, 0)).empty());
  EXPECT_TRUE(sequencer.Add(Scan("a", 1)).empty());
  EXPECT_EQ(Feed(sequencer, {Det("a", 1)}, /*drain=*/false),
            (std::vector<std::string>{"K a 1", "D a 1", "S a 1", "V a 1"}));
  // A keyframe with its detections and scan goes without a vector; one that comes later goes at once.
  EXPECT_EQ(Feed(sequencer, {Kf("a", 2, 100), Det("a", 2), Scan("a", 2)}, /*drain=*/false),
            (std::vector<std::string>{"K a 2", "D a 2", "S a 2"}));
  EXPECT_EQ(Feed(sequencer, {Vec("a", 2)}, /*drain=*/false), (std::vector<std::string>{"V a 2"}));
}

TEST(SampleSequencer, AKeyframeWithoutDetectionsGoesAfterMaxWaitLaterKeyframes) {
  SampleSequencerOptions options = Started();
  options.max_wait_keyframes = 2;
  SampleSequencer sequencer(options);
  std::vector<Sample> samples = {Kf("a", 1, 0), Kf("a", 2, 100)};
  EXPECT_TRUE(Feed(sequencer, samples, /*drain=*/false).empty());
  std::vector<std::string> out;
  for (const Sample& s : sequencer.Add(Kf("a", 3, 200))) out.push_back(Name(s));
  EXPECT_EQ(out, (std::vector<std::string>{"K a 1"}));
  out.clear();
  for (const Sample& s : sequencer.Drain()) out.push_back(Name(s));
  EXPECT_EQ(out, (std::vector<std::string>{"K a 2", "K a 3"}));
}

// The keyframes' topic far ahead of the detections' (another reader, another thread): keyframe 1,
// which has no detection set, goes once the robot's detections reach keyframe 1 + jitter, not
// after so many later keyframes came: how far a topic lags does not change the order.
TEST(SampleSequencer, AKeyframeWithoutDetectionsGoesOnceItsRobotsDetectionsPassedIt) {
  SampleSequencerOptions options = Started();
  options.stream_jitter_keyframes = 2;
  SampleSequencer sequencer(options);
  std::vector<Sample> samples;
  for (uint64_t id = 1; id <= 10; ++id) {
    samples.push_back(Kf("a", id, static_cast<int>(id) * 100));
    samples.push_back(Scan("a", id));
  }
  EXPECT_TRUE(Feed(sequencer, samples, /*drain=*/false).empty()) << "every keyframe waits for its detections";
  std::vector<std::string> out = Feed(sequencer, {Det("a", 2)}, /*drain=*/false);
  EXPECT_TRUE(out.empty()) << "a detection set of keyframe 1 may still come after keyframe 2's";
  out = Feed(sequencer, {Det("a", 3)}, /*drain=*/false);
  EXPECT_EQ(out, (std::vector<std::string>{"K a 1", "S a 1", "K a 2", "D a 2", "S a 2", "K a 3", "D a 3", "S a 3"}));
}

TEST(SampleSequencer, RobotsAreMergedByStampBehindTheWatermark) {
  SampleSequencer sequencer(Started());
  // b's keyframe at 50 ms is complete first, but a (heard from at 0 ms) may still send older ones.
  std::vector<Sample> samples = {Kf("a", 1, 0),   Kf("b", 1, 50), Det("b", 1), Scan("b", 1),
                                 Det("a", 1),     Scan("a", 1)};
  std::vector<std::string> order = Feed(sequencer, samples, /*drain=*/false);
  EXPECT_EQ(order, (std::vector<std::string>{"K a 1", "D a 1", "S a 1"})) << "b waits: a may send one before 50 ms";
  for (const Sample& s : sequencer.Add(Kf("a", 2, 100))) order.push_back(Name(s));
  EXPECT_EQ(order.back(), "S b 1") << "a's newest (100 ms) is newer than b's held keyframe";
}

TEST(SampleSequencer, ALateRobotIsNotWaitedFor) {
  SampleSequencerOptions options = Started();
  options.watermark_ns = 1'000'000'000;  // 1 s
  SampleSequencer sequencer(options);
  Feed(sequencer, {Kf("b", 1, 0), Det("b", 1), Scan("b", 1)}, /*drain=*/false);
  // a's keyframe at 5 s: b's newest is 5 s older than it, past the watermark.
  const auto order = Feed(sequencer, {Kf("a", 1, 5000), Det("a", 1), Scan("a", 1)}, /*drain=*/false);
  EXPECT_EQ(order, (std::vector<std::string>{"K a 1", "D a 1", "S a 1"}));
}

// A feeder faster than real time: b lags a by far more than the watermark but is still sending,
// so a waits for it, until b has been silent for `silence`.
TEST(SampleSequencer, ALaggingRobotStillSendingIsWaitedForUntilItFallsSilent) {
  SampleSequencerOptions options = Started();
  options.watermark_ns = 1'000'000'000;     // 1 s
  options.silence = std::chrono::milliseconds(500);
  SampleSequencer sequencer(options);
  const SampleSequencer::Clock::time_point t0{};
  const auto at = [&](int ms) { return t0 + std::chrono::milliseconds(ms); };
  std::vector<std::string> order;
  const auto feed = [&](Sample s, int ms) {
    for (const Sample& out : sequencer.Add(std::move(s), at(ms))) order.push_back(Name(out));
  };
  for (Sample s : std::vector<Sample>{Kf("b", 1, 0), Det("b", 1), Scan("b", 1)}) feed(std::move(s), 0);
  // a's keyframe at 5 s stamp, 100 ms later: b's newest is 5 s older, but b was heard 100 ms ago.
  for (Sample s : std::vector<Sample>{Kf("a", 1, 5000), Det("a", 1), Scan("a", 1)}) feed(std::move(s), 100);
  EXPECT_EQ(order, (std::vector<std::string>{"K b 1", "D b 1", "S b 1"})) << "a waits for b";
  for (Sample s : std::vector<Sample>{Kf("b", 2, 3000), Det("b", 2), Scan("b", 2)}) feed(std::move(s), 200);
  EXPECT_EQ(order.back(), "S b 2") << "b's keyframe at 3 s goes before a's at 5 s, as a run in real time gives";
  feed(Kf("a", 2, 6000), 800);  // b silent for 600 ms: a's keyframe 1 goes without waiting
  EXPECT_EQ(order.back(), "S a 1");
}

TEST(SampleSequencer, OrphanDetectionsAndOldIdsPassOnAndNothingIsHeldForever) {
  SampleSequencerOptions options = Started();
  options.max_held_keyframes = 4;
  SampleSequencer sequencer(options);
  // Detections of keyframe 1 that never comes, then keyframe 2 complete: 1's go after it.
  EXPECT_EQ(Feed(sequencer, {Det("a", 1), Kf("a", 2, 0), Det("a", 2), Scan("a", 2)}, /*drain=*/false),
            (std::vector<std::string>{"K a 2", "D a 2", "S a 2", "D a 1"}));
  EXPECT_EQ(Feed(sequencer, {Kf("a", 2, 0)}, /*drain=*/false), (std::vector<std::string>{"K a 2"}))
      << "a repeated id goes on at once: the segmenter ignores it";
  // A robot that sends detections only: the oldest go once it holds more than max_held_keyframes.
  std::vector<Sample> detections_only;
  for (uint64_t id = 10; id < 20; ++id) detections_only.push_back(Det("z", id));
  const auto order = Feed(sequencer, detections_only, /*drain=*/false);
  EXPECT_EQ(order.size(), 10u - options.max_held_keyframes);
  EXPECT_EQ(order.front(), "D z 10");
}

TEST(SampleSequencer, AtTheStartARobotNotHeardFromYetIsWaitedFor) {
  SampleSequencerOptions options;
  options.startup_ns = 1'000'000'000;  // 1 s
  SampleSequencer sequencer(options);
  // a is complete at once, but b's first keyframe (20 ms) comes after it: it still goes first.
  auto order = Feed(sequencer, {Kf("a", 1, 50), Det("a", 1), Scan("a", 1), Kf("b", 1, 20), Det("b", 1), Scan("b", 1)},
                    /*drain=*/false);
  EXPECT_TRUE(order.empty()) << "nothing goes within 1 s of the first stamp ...";
  order = Feed(sequencer, {Kf("a", 2, 1100)}, /*drain=*/false);
  EXPECT_EQ(order, (std::vector<std::string>{"K b 1", "D b 1", "S b 1"})) << "... until a keyframe 1 s newer has come";
  order = Feed(sequencer, {Kf("b", 2, 1200)}, /*drain=*/false);
  EXPECT_EQ(order, (std::vector<std::string>{"K a 1", "D a 1", "S a 1"})) << "b is past a's keyframe now";
}

TEST(SampleSequencer, LoopClosuresWaitForBothKeyframes) {
  SampleSequencer sequencer(Started());
  core::LoopClosure closure;
  closure.robot_id = "a";
  closure.keyframe_id = 2;
  closure.matched_robot_id = "a";
  closure.matched_keyframe_id = 1;
  auto order = Feed(sequencer, {closure, Kf("a", 1, 0), Det("a", 1), Scan("a", 1), Kf("a", 2, 100),
                                Det("a", 2), Scan("a", 2)},
                    /*drain=*/false);
  EXPECT_EQ(order.size(), 6u) << "the closure at keyframe 2 goes just before keyframe 3";
  order = Feed(sequencer, {Kf("a", 3, 200), Det("a", 3), Scan("a", 3)}, /*drain=*/false);
  EXPECT_EQ(order, (std::vector<std::string>{"L a 2", "K a 3", "D a 3", "S a 3"}));
  closure.keyframe_id = 1;  // late: robot a's keyframe 2 went already
  EXPECT_EQ(Feed(sequencer, {closure}, /*drain=*/false), (std::vector<std::string>{"L a 1"}));
}

// The rule's promise: however the three robots' three topics interleave on arrival (each topic of
// each robot in its own order, as one DDS writer delivers), the segmenter is handed the same order.
TEST(SampleSequencer, EveryArrivalInterleavingGivesTheSameOrder) {
  std::vector<std::vector<Sample>> streams;  // per robot and topic
  for (const std::string robot : {"a", "b", "c"}) {
    std::vector<Sample> keyframes, detections, scans;
    for (uint64_t id = 1; id <= 20; ++id) {
      const int64_t stamp = static_cast<int64_t>(id) * 300 + (robot[0] - 'a') * 100;
      keyframes.push_back(Kf(robot, id, stamp));
      detections.push_back(Det(robot, id));
      scans.push_back(Scan(robot, id));
    }
    streams.push_back(keyframes);
    streams.push_back(detections);
    streams.push_back(scans);
  }
  SampleSequencerOptions options;  // with the start-up wait
  options.max_wait_keyframes = 1000;  // here every keyframe's detections and scan do come
  std::vector<std::string> first;
  std::mt19937 rng(7);
  for (int run = 0; run < 50; ++run) {
    // Every robot is heard from at the start (within startup_ns; later robots are late joiners) ...
    std::vector<Sample> arrival;
    std::vector<size_t> next(streams.size(), 0);
    for (size_t s = 0; s < streams.size(); s += 3) arrival.push_back(streams[s][next[s]++]);
    // ... then the nine streams merge in a random order, bursts included.
    while (true) {
      std::vector<size_t> open;
      for (size_t s = 0; s < streams.size(); ++s) {
        if (next[s] < streams[s].size()) open.push_back(s);
      }
      if (open.empty()) break;
      const size_t s = open[rng() % open.size()];
      const size_t burst = 1 + rng() % 5;
      for (size_t i = 0; i < burst && next[s] < streams[s].size(); ++i) arrival.push_back(streams[s][next[s]++]);
    }
    SampleSequencer sequencer(options);
    const std::vector<std::string> order = Feed(sequencer, arrival);
    ASSERT_EQ(order.size(), 180u);
    if (run == 0) first = order;
    ASSERT_EQ(order, first) << "run " << run;
  }
  EXPECT_EQ(first[0], "K a 1");
  EXPECT_EQ(first[3], "K b 1");
  EXPECT_EQ(first[6], "K c 1");
}

}  // namespace
}  // namespace placegraph::mapping
