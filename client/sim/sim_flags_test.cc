#include "client/sim/sim_flags.h"

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

Result<SimulationOptions> Parse(const std::vector<std::string>& args) {
  options::Flags flags;
  DefineSimulationFlags(flags);
  if (Status s = flags.Parse(args); !s.ok()) return s;
  return SimulationOptionsFromFlags(flags);
}

TEST(SimulationOptionsFromFlags, DefaultsAreTheOptionsDefaults) {
  const auto o = Parse({});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  const SimulationOptions defaults;
  EXPECT_EQ(o->detections.aperture_deg, defaults.detections.aperture_deg);
  EXPECT_EQ(o->scans.range_max_m, defaults.scans.range_max_m);
  EXPECT_EQ(o->loop_closures.recall, defaults.loop_closures.recall);
  EXPECT_EQ(o->fleet.tour.num_robots, 3);
  EXPECT_TRUE(o->detections.enabled);
}

TEST(SimulationOptionsFromFlags, ModelFlagsReachTheirOptions) {
  const auto o = Parse({"--seed", "9", "--robots", "2", "--aperture-deg", "360", "--drift-xy", "0.02",
                        "--lost-probability=0.01", "--detection-delay", "2", "--no-scans", "--descriptors",
                        "--descriptor-bit-flip", "0.05", "--scan-range", "8", "--loop-recall", "0.5",
                        "--revisits", "5"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->seed, 9u);
  EXPECT_EQ(o->fleet.tour.num_robots, 2);
  EXPECT_EQ(o->detections.aperture_deg, 360.0);
  EXPECT_EQ(o->slam.drift_xy_m_per_sqrt_m, 0.02);
  EXPECT_EQ(o->slam.lost_probability, 0.01);
  EXPECT_EQ(o->detections.delay_keyframes, 2);
  EXPECT_FALSE(o->scans.enabled);
  EXPECT_TRUE(o->fleet.robot.attach_descriptors);
  EXPECT_EQ(o->slam.descriptor_bit_flip, 0.05);
  EXPECT_EQ(o->scans.range_max_m, 8.0);
  EXPECT_EQ(o->loop_closures.recall, 0.5);
  EXPECT_EQ(o->fleet.tour.revisits_per_robot, 5);
}

TEST(SimulationOptionsFromFlags, AProfileSetsItsFiguresAndAFlagOverridesOne) {
  const auto o = Parse({"--profile", "realistic", "--landmark-dropout", "0.1"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->slam.drift_xy_m_per_sqrt_m, 0.02);
  EXPECT_EQ(o->detections.delay_jitter_keyframes, 3);
  EXPECT_EQ(o->slam.landmark_dropout, 0.1);
}

TEST(SimulationOptionsFromFlags, WithoutAProfileTheRunIsIdeal) {
  const auto o = Parse({});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->slam.drift_xy_m_per_sqrt_m, 0.0);
  EXPECT_EQ(o->slam.landmark_dropout, 0.0);
}

TEST(SimulationOptionsFromFlags, AnUnknownProfileIsRefused) {
  const auto o = Parse({"--profile", "perfect"});
  EXPECT_EQ(o.status().code(), ErrorCode::kInvalidArgument);
}

TEST(SimulationOptionsFromFlags, ANonNumberNamesTheFlag) {
  const auto o = Parse({"--miss-probability", "often"});
  EXPECT_EQ(o.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(o.status().message().find("--miss-probability"), std::string::npos);
}

TEST(SimulationOptionsFromFlags, AnOutOfRangeValueNamesTheRule) {
  const auto o = Parse({"--aperture-deg", "0"});
  EXPECT_EQ(o.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(o.status().message().find("aperture_deg"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
