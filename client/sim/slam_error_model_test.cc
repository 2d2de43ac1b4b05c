#include "client/sim/slam_error_model.h"

#include <bit>
#include <cmath>

#include <gtest/gtest.h>

namespace placegraph::sim {
namespace {

TEST(PoseErrorModel, DefaultsReportTheTruePose) {
  PoseErrorModel model(SlamErrorOptions{}, Rng(1));
  const core::Pose truth = core::Pose::Planar(3.0, -2.0, 0.7);
  const core::Pose estimate = model.Estimate(truth, 5.0);
  EXPECT_NEAR((estimate.translation - truth.translation).norm(), 0.0, 1e-12);
  EXPECT_NEAR(estimate.yaw(), 0.7, 1e-12);
}

TEST(PoseErrorModel, DriftGrowsWithDistanceAndResetClearsIt) {
  SlamErrorOptions options;
  options.drift_xy_m_per_sqrt_m = 0.1;
  // Mean squared error over many robots: 2 * sigma^2 * metres driven (a random walk in x and y).
  double short_error = 0.0, long_error = 0.0;
  const int robots = 400;
  for (int r = 0; r < robots; ++r) {
    PoseErrorModel model(options, Rng(100 + r));
    const core::Pose truth = core::Pose::Planar(0, 0, 0);
    core::Pose e;
    for (int i = 0; i < 4; ++i) e = model.Estimate(truth, 0.5);  // 2 m
    short_error += e.translation.squaredNorm();
    for (int i = 0; i < 36; ++i) e = model.Estimate(truth, 0.5);  // 20 m
    long_error += e.translation.squaredNorm();
    model.Reset();
    EXPECT_NEAR(model.Estimate(truth, 0.0).translation.norm(), 0.0, 1e-12);
  }
  EXPECT_NEAR(short_error / robots, 2 * 0.01 * 2.0, 0.01);
  EXPECT_NEAR(long_error / robots, 2 * 0.01 * 20.0, 0.08);
}

TEST(DropLandmarks, KeepsOrderAndDropsAtTheRate) {
  std::vector<uint64_t> ids(10000);
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = i + 1;
  Rng rng(2);
  EXPECT_EQ(DropLandmarks(ids, 0.0, rng), ids);
  EXPECT_TRUE(DropLandmarks(ids, 1.0, rng).empty());
  const std::vector<uint64_t> kept = DropLandmarks(ids, 0.25, rng);
  EXPECT_TRUE(std::is_sorted(kept.begin(), kept.end()));
  EXPECT_NEAR(kept.size() / 10000.0, 0.75, 0.02);
}

TEST(FlipDescriptorBits, FlipsAboutTheWantedShareOfBits) {
  std::vector<uint8_t> original(32 * 500);
  Rng fill(3);
  for (uint8_t& b : original) b = static_cast<uint8_t>(fill.NextU64());
  std::vector<uint8_t> noisy = original;
  Rng rng(4);
  FlipDescriptorBits(noisy, 0.0, rng);
  EXPECT_EQ(noisy, original);
  FlipDescriptorBits(noisy, 0.1, rng);
  int flipped = 0;
  for (size_t i = 0; i < original.size(); ++i) flipped += std::popcount(static_cast<unsigned>(original[i] ^ noisy[i]));
  EXPECT_NEAR(flipped / (8.0 * original.size()), 0.1, 0.01);
}

TEST(SlamErrorOptions, ValidateNamesTheBrokenRule) {
  SlamErrorOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.landmark_dropout = 2.0;
  EXPECT_NE(o.Validate().message().find("landmark_dropout"), std::string::npos);
  o = SlamErrorOptions{};
  o.lost_min_distance_m = 5.0;
  o.lost_max_distance_m = 1.0;
  EXPECT_NE(o.Validate().message().find("lost_max_distance_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
