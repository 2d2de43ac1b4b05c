#include "client/sim/sensor_profile.h"

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

TEST(SensorProfile, NamesParseBackToTheirProfile) {
  for (const std::string& name : SensorProfileNames()) {
    const auto profile = ParseSensorProfile(name);
    ASSERT_TRUE(profile.has_value()) << name;
    EXPECT_EQ(SensorProfileName(*profile), name);
  }
  EXPECT_FALSE(ParseSensorProfile("perfect").has_value());
  EXPECT_FALSE(ParseSensorProfile("").has_value());
}

TEST(SensorProfile, IdealIsTheDefaultOptions) {
  SimulationOptions o;
  ApplySensorProfile(SensorProfile::kHarsh, o);
  ApplySensorProfile(SensorProfile::kIdeal, o);
  const SimulationOptions d;
  EXPECT_EQ(o.slam.drift_xy_m_per_sqrt_m, d.slam.drift_xy_m_per_sqrt_m);
  EXPECT_EQ(o.slam.landmark_dropout, d.slam.landmark_dropout);
  EXPECT_EQ(o.slam.lost_probability, d.slam.lost_probability);
  EXPECT_EQ(o.detections.delay_jitter_keyframes, d.detections.delay_jitter_keyframes);
  EXPECT_EQ(o.scans.range_noise_m, d.scans.range_noise_m);
}

TEST(SensorProfile, RealisticIsTheVisualSlamFrontEndOfIssue18) {
  SimulationOptions o;
  ApplySensorProfile(SensorProfile::kRealistic, o);
  EXPECT_EQ(o.slam.drift_xy_m_per_sqrt_m, 0.02);
  EXPECT_EQ(o.slam.drift_yaw_deg_per_sqrt_m, 0.3);
  EXPECT_EQ(o.slam.noise_xy_m, 0.03);
  EXPECT_EQ(o.slam.noise_yaw_deg, 1.0);
  EXPECT_EQ(o.slam.landmark_dropout, 0.33);
  EXPECT_EQ(o.slam.lost_probability, 0.005);
  EXPECT_EQ(o.detections.delay_jitter_keyframes, 3);
  EXPECT_TRUE(o.Validate().ok()) << o.Validate().ToString();
}

TEST(SensorProfile, HarshDoublesEveryErrorOfRealistic) {
  SimulationOptions realistic, harsh;
  ApplySensorProfile(SensorProfile::kRealistic, realistic);
  ApplySensorProfile(SensorProfile::kHarsh, harsh);
  EXPECT_EQ(harsh.slam.drift_xy_m_per_sqrt_m, 2 * realistic.slam.drift_xy_m_per_sqrt_m);
  EXPECT_EQ(harsh.slam.drift_yaw_deg_per_sqrt_m, 2 * realistic.slam.drift_yaw_deg_per_sqrt_m);
  EXPECT_EQ(harsh.slam.noise_xy_m, 2 * realistic.slam.noise_xy_m);
  EXPECT_EQ(harsh.slam.noise_yaw_deg, 2 * realistic.slam.noise_yaw_deg);
  EXPECT_EQ(harsh.slam.landmark_dropout, 2 * realistic.slam.landmark_dropout);
  EXPECT_EQ(harsh.slam.lost_probability, 2 * realistic.slam.lost_probability);
  EXPECT_EQ(harsh.detections.delay_jitter_keyframes, 2 * realistic.detections.delay_jitter_keyframes);
  EXPECT_EQ(harsh.scans.range_noise_m, 2 * realistic.scans.range_noise_m);
  EXPECT_EQ(harsh.scans.bad_beam_probability, 2 * realistic.scans.bad_beam_probability);
  EXPECT_TRUE(harsh.Validate().ok()) << harsh.Validate().ToString();
}

TEST(SensorProfile, LeavesFieldsItDoesNotOwnAlone) {
  SimulationOptions o;
  o.detections.aperture_deg = 360.0;
  o.fleet.tour.num_robots = 5;
  ApplySensorProfile(SensorProfile::kHarsh, o);
  EXPECT_EQ(o.detections.aperture_deg, 360.0);
  EXPECT_EQ(o.fleet.tour.num_robots, 5);
}

}  // namespace
}  // namespace placegraph::sim
