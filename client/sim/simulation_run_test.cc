#include "client/sim/simulation_run.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"
#include "client/sim/visibility.h"

namespace placegraph::sim {
namespace {

const World& SmallWorld() { return testing::SmallWorld(4); }

SimulationOptions Options(uint64_t seed = 1) {
  SimulationOptions o;
  o.seed = seed;
  o.fleet.tour.num_robots = 2;
  o.fleet.robot.map_id = "floor-1";
  return o;
}

SimulationRun Simulate(const SimulationOptions& options) {
  Result<SimulationRun> run = SimulateRun(SmallWorld(), options);
  EXPECT_TRUE(run.ok()) << run.status().ToString();
  return std::move(run).value();
}

const SimulationRun& DefaultRun() {
  static const SimulationRun run = Simulate(Options());
  return run;
}

TEST(SimulateRun, EveryKeyframeComesFirstThenItsScanAndOneDetectionSet) {
  const SimulationRun& run = DefaultRun();
  ASSERT_EQ(run.robots.size(), 2u);
  for (const RobotRun& robot : run.robots) {
    uint64_t last_keyframe = 0;
    std::set<uint64_t> detected;
    int64_t last_publish = INT64_MIN;
    for (const SimulationEvent& e : robot.events) {
      EXPECT_GE(e.publish_ns, last_publish);
      last_publish = e.publish_ns;
      if (const core::Keyframe* k = e.keyframe()) {
        EXPECT_EQ(k->keyframe_id, last_keyframe + 1);
        EXPECT_EQ(k->robot_id, robot.robot_id);
        EXPECT_EQ(k->map_id, "floor-1");
        last_keyframe = k->keyframe_id;
      } else if (const core::Scan* s = e.scan()) {
        EXPECT_EQ(s->keyframe_id, last_keyframe);  // right after its keyframe
        EXPECT_EQ(s->ranges_m.size(), 181u);
        EXPECT_EQ(s->qualities.size(), 181u);
      } else if (const core::DetectionSet* d = e.detections()) {
        EXPECT_LE(d->keyframe_id, last_keyframe);
        EXPECT_TRUE(detected.insert(d->keyframe_id).second) << "twice: " << d->keyframe_id;
      }
    }
    EXPECT_EQ(robot.keyframes.size(), last_keyframe);
    EXPECT_EQ(detected.size(), last_keyframe);
    for (size_t i = 0; i < robot.keyframes.size(); ++i) EXPECT_EQ(robot.keyframes[i].keyframe_id, i + 1);
  }
}

TEST(SimulateRun, LateDetectionsArePublishedWithTheKeyframeTheyWaitFor) {
  SimulationOptions options = Options();
  options.detections.delay_keyframes = 3;
  const SimulationRun run = Simulate(options);
  for (const RobotRun& robot : run.robots) {
    uint64_t last_keyframe = 0;
    for (const SimulationEvent& e : robot.events) {
      if (const core::Keyframe* k = e.keyframe()) last_keyframe = k->keyframe_id;
      if (const core::DetectionSet* d = e.detections()) {
        // Three keyframes late, except the last ones, flushed when the tour ends.
        if (d->keyframe_id + 3 <= robot.keyframes.size()) {
          EXPECT_EQ(last_keyframe, d->keyframe_id + 3);
        }
      }
    }
  }
}

TEST(SimulateRun, WhatARobotReportsIsInSightOfItsTruePose) {
  const SimulationRun& run = DefaultRun();
  const World& world = SmallWorld();
  size_t landmarks = 0, objects = 0;
  for (const RobotRun& robot : run.robots) {
    for (const SimulationEvent& e : robot.events) {
      const core::Keyframe* k = e.keyframe();
      if (!k) continue;
      const KeyframeTruth& truth = robot.keyframes[k->keyframe_id - 1];
      const CellIndex from = world.grid.WorldToCell(truth.true_pose.translation.head<2>());
      for (const uint64_t id : k->landmark_ids) {
        EXPECT_TRUE(LineOfSight(world.grid, from, world.landmarks[id - 1].anchor)) << "landmark " << id;
        ++landmarks;
      }
      for (const uint32_t id : truth.detection_object_ids) {
        if (id == 0) continue;
        EXPECT_TRUE(LineOfSight(world.grid, from, world.grid.WorldToCell(run.truth.objects[id - 1].position)));
        ++objects;
      }
    }
  }
  EXPECT_GT(landmarks, 1000u);
  EXPECT_GT(objects, 50u);
}

TEST(SimulateRun, ToursVisitEveryReachableRoomAndRevisitSome) {
  const SimulationRun& run = DefaultRun();
  std::map<uint32_t, std::set<size_t>> visitors;
  std::map<uint32_t, int> entries;  // times a robot entered the room
  for (size_t r = 0; r < run.robots.size(); ++r) {
    uint32_t previous = 0;
    for (const KeyframeTruth& k : run.robots[r].keyframes) {
      visitors[k.room_label].insert(r);
      if (k.room_label != previous && k.room_label != 0) ++entries[k.room_label];
      previous = k.room_label;
    }
  }
  for (const RoomTruth& room : run.truth.rooms) {
    const bool unreachable = std::count(run.truth.unreachable_rooms.begin(), run.truth.unreachable_rooms.end(),
                                        room.label) > 0;
    if (!unreachable) {
      EXPECT_TRUE(visitors.count(room.label)) << room.name;
    }
  }
  const auto revisited = std::count_if(run.truth.rooms.begin(), run.truth.rooms.end(), [&](const RoomTruth& room) {
    return room.category != RoomCategory::kCorridor && entries[room.label] >= 2;
  });
  EXPECT_GE(revisited, 3);
}

TEST(SimulateRun, WithoutNoiseTheReportedPoseIsTheTruePose) {
  SimulationOptions options = Options();
  options.slam = SlamErrorOptions{};  // the defaults add no error
  const SimulationRun run = Simulate(options);
  for (const RobotRun& robot : run.robots) {
    for (const SimulationEvent& e : robot.events) {
      if (const core::Keyframe* k = e.keyframe()) {
        const core::Pose& truth = robot.keyframes[k->keyframe_id - 1].true_pose;
        EXPECT_NEAR((k->pose.translation - truth.translation).norm(), 0.0, 1e-9);
        EXPECT_NEAR(k->pose.yaw(), truth.yaw(), 1e-9);
        EXPECT_EQ(k->tracking, core::TrackingState::kOk);
      }
    }
  }
}

TEST(SimulateRun, DriftMakesThePoseWanderFromTheTruth) {
  SimulationOptions options = Options();
  options.slam.drift_xy_m_per_sqrt_m = 0.05;
  options.slam.loop_closure_resets_drift = false;
  options.loop_closures.enabled = false;
  const SimulationRun run = Simulate(options);
  double worst = 0.0;
  for (const RobotRun& robot : run.robots) {
    for (const SimulationEvent& e : robot.events) {
      if (const core::Keyframe* k = e.keyframe()) {
        const core::Pose& truth = robot.keyframes[k->keyframe_id - 1].true_pose;
        worst = std::max(worst, (k->pose.translation - truth.translation).norm());
      }
    }
  }
  EXPECT_GT(worst, 0.3);
}

TEST(SimulateRun, TrackingLossStopsKeyframesThenResumesRelocalized) {
  SimulationOptions options = Options();
  options.slam.lost_probability = 0.02;
  options.slam.lost_min_distance_m = 2.0;
  options.slam.lost_max_distance_m = 3.0;
  const SimulationRun run = Simulate(options);
  int episodes = 0;
  for (const RobotRun& robot : run.robots) {
    const core::Keyframe* previous = nullptr;
    for (const SimulationEvent& e : robot.events) {
      const core::Keyframe* k = e.keyframe();
      if (!k) continue;
      EXPECT_NE(k->tracking, core::TrackingState::kLost);  // lost robots publish nothing
      if (k->tracking == core::TrackingState::kRelocalized && previous) {
        ++episodes;
        // At least the lost distance between the last keyframe before and the first after
        // (the path may have turned, so only along it; straight-line is a lower bound of 0).
        const double gap = (robot.keyframes[k->keyframe_id - 1].true_pose.translation -
                            robot.keyframes[previous->keyframe_id - 1].true_pose.translation)
                               .norm();
        EXPECT_GT(gap, 0.5);
      }
      previous = k;
    }
  }
  EXPECT_GT(episodes, 3);
}

TEST(SimulateRun, LoopClosuresPointAtAnEarlierKeyframeOfTheSamePlace) {
  const SimulationRun& run = DefaultRun();
  std::map<std::string, size_t> index;
  for (size_t r = 0; r < run.robots.size(); ++r) index[run.robots[r].robot_id] = r;
  size_t closures = 0;
  for (const RobotRun& robot : run.robots) {
    for (const SimulationEvent& e : robot.events) {
      const core::LoopClosure* l = e.loop_closure();
      if (!l) continue;
      ++closures;
      const RobotRun& matched = run.robots[index.at(l->matched_robot_id)];
      ASSERT_LE(l->matched_keyframe_id, matched.keyframes.size());
      const KeyframeTruth& a = robot.keyframes[l->keyframe_id - 1];
      const KeyframeTruth& b = matched.keyframes[l->matched_keyframe_id - 1];
      EXPECT_EQ(a.room_label, b.room_label);
      EXPECT_LE((a.true_pose.translation - b.true_pose.translation).norm(), 1.0 + 1e-9);
      EXPECT_NEAR(l->relative_pose.translation.norm(), (a.true_pose.translation - b.true_pose.translation).norm(), 1e-9);
      if (&matched == &robot) {
        EXPECT_GE(l->keyframe_id, l->matched_keyframe_id + 30);
      }
      EXPECT_GE(l->score, 0.5f);
    }
  }
  EXPECT_GT(closures, 5u);

  SimulationOptions no_recall = Options();
  no_recall.loop_closures.recall = 0.0;
  for (const RobotRun& robot : Simulate(no_recall).robots) {
    EXPECT_EQ(std::count_if(robot.events.begin(), robot.events.end(),
                            [](const SimulationEvent& e) { return e.loop_closure() != nullptr; }),
              0);
  }
}

TEST(SimulateRun, GroundTruthNamesTheRoomOfEveryKeyframeAndJunctionsOnlyInCorridors) {
  const SimulationRun& run = DefaultRun();
  const World& world = SmallWorld();
  std::set<core::JunctionType> seen;
  for (const RobotRun& robot : run.robots) {
    for (const KeyframeTruth& k : robot.keyframes) {
      const uint32_t at = world.labels.LabelAt(Eigen::Vector2d(k.true_pose.translation.head<2>()));
      if (at != 0) {
        EXPECT_EQ(k.room_label, at);
      }
      if (k.junction != core::JunctionType::kNone) {
        ASSERT_NE(k.room_label, 0u);
        EXPECT_EQ(run.truth.rooms[k.room_label - 1].category, RoomCategory::kCorridor);
      }
      seen.insert(k.junction);
    }
  }
  EXPECT_GE(seen.size(), 3u);  // NONE and at least two junction types along the tours
  EXPECT_EQ(run.truth.rooms.size(), world.rooms.size());
  EXPECT_EQ(run.truth.grid, world.grid);
  EXPECT_EQ(run.truth.labels, world.labels);
}

TEST(FleetOrder, MergesRobotsByPublishTimeKeepingEachRobotsOrder) {
  const SimulationRun& run = DefaultRun();
  const std::vector<EventRef> order = FleetOrder(run);
  size_t total = 0;
  for (const RobotRun& robot : run.robots) total += robot.events.size();
  ASSERT_EQ(order.size(), total);
  std::vector<size_t> next(run.robots.size(), 0);
  int64_t last = INT64_MIN;
  for (const EventRef& ref : order) {
    EXPECT_EQ(ref.event, next[ref.robot]++);
    const int64_t t = run.robots[ref.robot].events[ref.event].publish_ns;
    EXPECT_GE(t, last);
    last = t;
  }
}

TEST(SimulationOptions, ValidateNamesTheBrokenPart) {
  SimulationOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.detections.aperture_deg = 0.0;
  EXPECT_NE(o.Validate().message().find("aperture_deg"), std::string::npos);
  const auto run = SimulateRun(SmallWorld(), o);
  EXPECT_EQ(run.status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace placegraph::sim
