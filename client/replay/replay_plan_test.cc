#include "client/replay/replay_plan.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

namespace placegraph::replay {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::string Flaser(int n, double range, double x, double y, double theta, double t) {
  std::string line = "FLASER " + std::to_string(n);
  for (int i = 0; i < n; ++i) line += " " + std::to_string(range);
  char tail[160];
  std::snprintf(tail, sizeof(tail), " %g %g %g 0 0 0 %.6f pippo %.6f\n", x, y, theta, t, t);
  return line + tail;
}

ReplayOptions Options() {
  ReplayOptions o;
  o.map_id = "intel";
  o.robot_id = "carmen-1";
  return o;
}

std::vector<const core::Scan*> Scans(const ReplayPlan& plan) {
  std::vector<const core::Scan*> out;
  for (const ReplaySample& s : plan.samples) {
    if (const auto* scan = std::get_if<core::Scan>(&s)) out.push_back(scan);
  }
  return out;
}

TEST(PlanReplay, OneHundredEightyBeamsSpanMinusNinetyToEightyNineDegrees) {
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(Flaser(180, 2.0, 0, 0, 0, 1)), Options());
  ASSERT_TRUE(plan.ok()) << plan.status().ToString();
  const core::Scan& scan = *Scans(*plan)[0];
  EXPECT_NEAR(scan.angle_min_rad, -90.0 * kDegree, 1e-6);
  EXPECT_NEAR(scan.angle_increment_rad, 1.0 * kDegree, 1e-6);
  EXPECT_FLOAT_EQ(scan.range_max_m, 80.f);
  EXPECT_EQ(scan.ranges_m.size(), 180u);
  EXPECT_EQ(scan.qualities, std::vector<float>(180, 100.f));
}

TEST(PlanReplay, ThreeHundredSixtyOneBeamsAreHalfDegreesOverOneHundredEighty) {
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(Flaser(361, 2.0, 0, 0, 0, 1)), Options());
  ASSERT_TRUE(plan.ok());
  const core::Scan& scan = *Scans(*plan)[0];
  EXPECT_NEAR(scan.angle_increment_rad, 0.5 * kDegree, 1e-6);
  EXPECT_NEAR(scan.angle_min_rad + 360 * scan.angle_increment_rad, 90.0 * kDegree, 1e-5);
}

TEST(PlanReplay, ParamLinesGiveResolutionFieldOfViewAndRange) {
  const std::string params =
      "PARAM laser_front_laser_resolution 0.25 0 nohost 0\n"
      "PARAM robot_front_laser_max 50 0 nohost 0\n";
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(params + Flaser(721, 2.0, 0, 0, 0, 1)), Options());
  ASSERT_TRUE(plan.ok());
  const core::Scan& scan = *Scans(*plan)[0];
  EXPECT_NEAR(scan.angle_increment_rad, 0.25 * kDegree, 1e-6);
  EXPECT_FLOAT_EQ(scan.range_max_m, 50.f);
  EXPECT_EQ(plan->geometry.source, "PARAM laser_front_laser_resolution");

  // An unusual count with a stated field of view (here in degrees): the beams spread over it.
  const Result<ReplayPlan> wide =
      PlanReplay(ParseCarmenLog("PARAM laser_front_laser_fov 100 0 nohost 0\n" + Flaser(101, 2.0, 0, 0, 0, 1)), Options());
  ASSERT_TRUE(wide.ok());
  EXPECT_NEAR(Scans(*wide)[0]->angle_increment_rad, 1.0 * kDegree, 1e-6);
}

TEST(PlanReplay, NoReturnBeamsReadRangeMaxWithQualityZero) {
  std::string line = Flaser(180, 1.0, 0, 0, 0, 1);
  line.replace(line.find(" 1.000000"), 9, " 81.830000");  // the first beam: SICK's no-return code
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(line), Options());
  ASSERT_TRUE(plan.ok());
  const core::Scan& scan = *Scans(*plan)[0];
  EXPECT_FLOAT_EQ(scan.ranges_m[0], 80.f);
  EXPECT_FLOAT_EQ(scan.qualities[0], 0.f);
  EXPECT_FLOAT_EQ(scan.ranges_m[1], 1.f);
  EXPECT_FLOAT_EQ(scan.qualities[1], 100.f);
  EXPECT_EQ(plan->no_return_beams, 1u);
}

TEST(PlanReplay, KeyframesEveryHalfMetreAndEveryScanJoinedOrNot) {
  std::string text;
  for (int i = 0; i < 11; ++i) text += Flaser(180, 2.0, 0.1 * i, 0, 0, 10.0 + 0.2 * i);  // 1 m in 10 cm steps
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(text), Options());
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan->scans, 11u);
  EXPECT_EQ(plan->keyframes, 3u);  // at 0, 0.5 and 1.0 m
  ASSERT_EQ(plan->samples.size(), 14u);
  const auto* first = std::get_if<core::Keyframe>(&plan->samples[0]);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->keyframe_id, 1u);
  EXPECT_EQ(first->map_id, "intel");
  EXPECT_EQ(first->robot_id, "carmen-1");
  const auto scans = Scans(*plan);
  EXPECT_EQ(scans[0]->keyframe_id, 1u);
  EXPECT_EQ(scans[1]->keyframe_id, 0u);
  EXPECT_EQ(scans[5]->keyframe_id, 2u);
  EXPECT_EQ(scans[10]->keyframe_id, 3u);
  EXPECT_EQ(scans[10]->scan_id, 11u);
  // Every keyframe comes right before the scan taken with it.
  const auto* second = std::get_if<core::Keyframe>(&plan->samples[6]);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->keyframe_id, 2u);
  EXPECT_NEAR(second->pose.translation.x(), 0.5, 1e-9);

  ReplayOptions every = Options();
  every.keyframe_distance_m = 0.0;
  EXPECT_EQ(PlanReplay(ParseCarmenLog(text), every)->keyframes, 11u);
}

TEST(PlanReplay, StampsKeepTheLogSpacingAndAlwaysIncrease) {
  ReplayOptions options = Options();
  options.start_stamp_ns = 1'000'000'000'000;
  const std::string text = Flaser(180, 2.0, 0, 0, 0, 1134863807.0) + Flaser(180, 2.0, 1, 0, 0, 1134863807.25) +
                           Flaser(180, 2.0, 2, 0, 0, 1134863807.25);  // a repeated timestamp
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(text), options);
  ASSERT_TRUE(plan.ok());
  const auto scans = Scans(*plan);
  EXPECT_EQ(scans[0]->stamp_ns, 1'000'000'000'000);
  EXPECT_EQ(scans[1]->stamp_ns, 1'000'250'000'000);
  EXPECT_EQ(scans[2]->stamp_ns, 1'000'251'000'000);
}

TEST(PlanReplay, TheLaserSitsFrontLaserOffsetAheadOfTheRobot) {
  const std::string text = "PARAM robot_frontlaser_offset -0.04 0 merci 0\n" + Flaser(360, 2.0, 1.0, 2.0, std::numbers::pi / 2, 1);
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(text), Options());
  ASSERT_TRUE(plan.ok());
  const auto* keyframe = std::get_if<core::Keyframe>(&plan->samples[0]);
  const core::Scan& scan = *Scans(*plan)[0];
  EXPECT_NEAR(keyframe->pose.translation.y(), 2.0, 1e-6);
  EXPECT_NEAR(scan.pose.translation.x(), 1.0, 1e-5);
  EXPECT_NEAR(scan.pose.translation.y(), 1.96, 1e-5);
  EXPECT_NEAR(scan.pose.yaw(), std::numbers::pi / 2, 1e-5);
}

TEST(PlanReplay, FirstAndMaxScansCutAPiece) {
  std::string text;
  for (int i = 0; i < 10; ++i) text += Flaser(180, 2.0, i, 0, 0, i);
  ReplayOptions options = Options();
  options.first_scan = 3;
  options.max_scans = 4;
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(text), options);
  ASSERT_TRUE(plan.ok());
  const auto scans = Scans(*plan);
  ASSERT_EQ(scans.size(), 4u);
  EXPECT_NEAR(scans[0]->pose.translation.x(), 3.0, 1e-9);
  EXPECT_EQ(scans[0]->scan_id, 1u);
  EXPECT_NEAR(scans[3]->pose.translation.x(), 6.0, 1e-9);
}

TEST(PlanReplay, ALogWithoutScansOrWithBadOptionsIsRefused) {
  const Result<ReplayPlan> empty = PlanReplay(ParseCarmenLog("FLASER 2 1\nODOM 0 0 0\n"), Options());
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.status().message().find("1 malformed"), std::string::npos) << empty.status().message();

  ReplayOptions no_map = Options();
  no_map.map_id.clear();
  const Result<ReplayPlan> refused = PlanReplay(ParseCarmenLog(Flaser(180, 2, 0, 0, 0, 0)), no_map);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("map id"), std::string::npos);
}

TEST(PlanReplay, RobotLaserLinesWinOverFlaserAndKeepTheirGeometry) {
  const std::string text = Flaser(180, 2.0, 0, 0, 0, 1) +
                           "ROBOTLASER1 0 -2.35 4.71 0.0065 5.6 0.01 0 3 1 9 3 0 "
                           "1.1 2.2 0.3 1.0 2.0 0.3 0 0 0.5 0.2 1 2.0 b21 2.0\n";
  const Result<ReplayPlan> plan = PlanReplay(ParseCarmenLog(text), Options());
  ASSERT_TRUE(plan.ok());
  EXPECT_TRUE(plan->robot_laser);
  EXPECT_EQ(plan->scans, 1u);
  const core::Scan& scan = *Scans(*plan)[0];
  EXPECT_FLOAT_EQ(scan.angle_min_rad, -2.35f);
  EXPECT_FLOAT_EQ(scan.angle_increment_rad, 0.0065f);
  EXPECT_FLOAT_EQ(scan.range_max_m, 5.6f);
  EXPECT_FLOAT_EQ(scan.ranges_m[1], 5.6f);  // 9 m is beyond the scanner's 5.6 m: no return
  EXPECT_FLOAT_EQ(scan.qualities[1], 0.f);
}

}  // namespace
}  // namespace placegraph::replay
