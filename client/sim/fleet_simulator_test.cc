#include "client/sim/fleet_simulator.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

const World& SmallWorld() { return testing::SmallWorld(5); }

FleetOptions Fleet(uint64_t seed) {
  FleetOptions o;
  o.tour.num_robots = 3;
  o.tour.seed = seed;
  o.robot.map_id = "floor-1";
  o.robot.attach_descriptors = true;
  return o;
}

TEST(SimulateFleet, KeyframesAreSpacedByDistanceOrTurnAndNeverMuchFurther) {
  const FleetOptions options = Fleet(1);
  const auto fleet = SimulateFleet(SmallWorld(), options);
  ASSERT_TRUE(fleet.ok()) << fleet.status().ToString();
  size_t pairs = 0;
  for (const auto& keyframes : *fleet) {
    ASSERT_GT(keyframes.size(), 10u);
    for (size_t i = 1; i < keyframes.size(); ++i) {
      const core::Pose& a = keyframes[i - 1].keyframe.pose;
      const core::Pose& b = keyframes[i].keyframe.pose;
      const double moved = (b.translation - a.translation).norm();
      const double turned = std::abs(AngleDifference(a.yaw(), b.yaw()));
      EXPECT_TRUE(moved >= 0.5 - 1e-6 || turned >= 15.0 * kDegree - 1e-6) << "keyframe " << i;
      EXPECT_LE(moved, 0.5 + options.robot.step_m + 1e-6) << "keyframe " << i;
      EXPECT_LE(turned, (15.0 + options.robot.turn_step_deg) * kDegree + 1e-6) << "keyframe " << i;
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 100u);
}

TEST(SimulateFleet, KeyframesCarryIdsPoseAndSortedVisibleLandmarks) {
  const auto fleet = SimulateFleet(SmallWorld(), Fleet(2));
  ASSERT_TRUE(fleet.ok());
  ASSERT_EQ(fleet->size(), 3u);
  size_t with_landmarks = 0, total = 0;
  for (size_t r = 0; r < fleet->size(); ++r) {
    int64_t last_stamp = -1;
    for (size_t i = 0; i < (*fleet)[r].size(); ++i) {
      const core::Keyframe& kf = (*fleet)[r][i].keyframe;
      EXPECT_EQ(kf.robot_id, "robot-" + std::to_string(r + 1));
      EXPECT_EQ(kf.map_id, "floor-1");
      EXPECT_EQ(kf.keyframe_id, i + 1);
      EXPECT_GT(kf.stamp_ns, last_stamp);
      last_stamp = kf.stamp_ns;
      EXPECT_EQ(kf.tracking, core::TrackingState::kOk);
      EXPECT_EQ(kf.pose.translation.z(), 0.0);
      EXPECT_NEAR(kf.pose.rotation.norm(), 1.0, 1e-12);
      EXPECT_TRUE(SmallWorld().grid.IsFree(SmallWorld().grid.WorldToCell(kf.pose.translation.head<2>())));
      EXPECT_TRUE(std::is_sorted(kf.landmark_ids.begin(), kf.landmark_ids.end()));
      ASSERT_EQ(kf.descriptors.size(), kf.landmark_ids.size() * core::kDescriptorBytes);
      if (!kf.landmark_ids.empty()) {
        const auto& d = SmallWorld().landmarks[kf.landmark_ids[0] - 1].descriptor;
        EXPECT_TRUE(std::equal(d.begin(), d.end(), kf.descriptors.begin()));
        ++with_landmarks;
      }
      ++total;
    }
  }
  EXPECT_GT(with_landmarks, total * 9 / 10);
}

TEST(SimulateFleet, SameSeedGivesIdenticalKeyframeSequences) {
  const auto a = SimulateFleet(SmallWorld(), Fleet(3));
  const auto b = SimulateFleet(SmallWorld(), Fleet(3));
  const auto c = SimulateFleet(SmallWorld(), Fleet(4));
  ASSERT_TRUE(a.ok() && b.ok() && c.ok());
  ASSERT_EQ(a->size(), b->size());
  for (size_t r = 0; r < a->size(); ++r) {
    ASSERT_EQ((*a)[r].size(), (*b)[r].size());
    for (size_t i = 0; i < (*a)[r].size(); ++i) {
      const core::Keyframe& x = (*a)[r][i].keyframe;
      const core::Keyframe& y = (*b)[r][i].keyframe;
      ASSERT_EQ(x.stamp_ns, y.stamp_ns);
      ASSERT_EQ(x.pose.translation, y.pose.translation);
      ASSERT_EQ(x.pose.rotation.coeffs(), y.pose.rotation.coeffs());
      ASSERT_EQ(x.landmark_ids, y.landmark_ids);
      ASSERT_EQ((*a)[r][i].true_room_label, (*b)[r][i].true_room_label);
    }
  }
  EXPECT_NE((*a)[0][0].keyframe.pose.translation, (*c)[0][0].keyframe.pose.translation);
}

TEST(SimulateFleet, TheFleetVisitsEveryReachableRoom) {
  const auto fleet = SimulateFleet(SmallWorld(), Fleet(1));
  ASSERT_TRUE(fleet.ok());
  std::set<uint32_t> visited;
  for (const auto& keyframes : *fleet) {
    for (const auto& kf : keyframes) visited.insert(kf.true_room_label);
  }
  const auto plan = PlanTours(SmallWorld(), Fleet(1).tour);
  ASSERT_TRUE(plan.ok());
  for (const Room& room : SmallWorld().rooms) {
    const bool unreachable = std::count(plan->unreachable_rooms.begin(), plan->unreachable_rooms.end(), room.label) > 0;
    if (!unreachable) {
      EXPECT_TRUE(visited.contains(room.label)) << room.name;
    }
  }
  EXPECT_TRUE(plan->unreachable_rooms.empty());
}

TEST(FleetSimulator, NextMergesRobotsInStampOrder) {
  auto fleet = FleetSimulator::Create(SmallWorld(), Fleet(6));
  ASSERT_TRUE(fleet.ok()) << fleet.status().ToString();
  int64_t last = -1;
  std::set<std::string> robots;
  size_t count = 0;
  while (auto kf = fleet->Next()) {
    EXPECT_GE(kf->keyframe.stamp_ns, last);
    last = kf->keyframe.stamp_ns;
    robots.insert(kf->keyframe.robot_id);
    ++count;
  }
  EXPECT_EQ(robots, (std::set<std::string>{"robot-1", "robot-2", "robot-3"}));
  EXPECT_GT(count, 100u);
}

TEST(FleetOptions, ValidateNamesTheBrokenRule) {
  FleetOptions o = Fleet(1);
  o.tour.num_robots = 0;
  EXPECT_NE(o.Validate().message().find("num_robots"), std::string::npos);
  EXPECT_FALSE(FleetSimulator::Create(SmallWorld(), o).ok());
  o = Fleet(1);
  o.robot.keyframe_distance_m = 0.0;
  EXPECT_NE(o.Validate().message().find("keyframe_distance_m"), std::string::npos);
  o = Fleet(1);
  o.visibility.max_range_m = -1.0;
  EXPECT_NE(o.Validate().message().find("max_range_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
