#include "client/sim/laser_scanner.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// A 20 m x 6 m hall whose free space spans x in [1, 19], y in [1, 5].
OccupancyGrid Hall() {
  OccupancyGrid grid = testing::SolidGrid(20.0, 6.0, 0.05);
  testing::CarveFree(grid, {1.0, 1.0}, {19.0, 5.0});
  return grid;
}

ScanOptions Exact() {
  ScanOptions o;
  o.range_noise_m = 0.0;
  o.bad_beam_probability = 0.0;
  return o;
}

TEST(LaserScanner, BeamTowardAWallReadsItsDistance) {
  const OccupancyGrid grid = Hall();
  const LaserScanner scanner(grid, Exact());
  // Free cells end at centre 19.0 - 0.025 + ... : the wall's face is at x = 19.0 (cell edge).
  Rng rng(1);
  const LaserReadings scan = scanner.Scan({15.0, 3.0}, 0.0, rng);
  ASSERT_EQ(scan.ranges_m.size(), 181u);
  EXPECT_NEAR(scan.ranges_m[90], 4.0, 0.051);   // straight ahead: the east wall
  EXPECT_NEAR(scan.ranges_m[180], 2.0, 0.051);  // +90°: the north wall at y = 5
  EXPECT_NEAR(scan.ranges_m[0], 2.0, 0.051);    // -90°: the south wall at y = 1
  // 45° left: the north wall, 2 m up, so 2 * sqrt(2) along the beam.
  EXPECT_NEAR(scan.ranges_m[135], 2.0 * std::numbers::sqrt2, 0.075);
  EXPECT_NEAR(scanner.CastRay({15.0, 3.0}, std::numbers::pi), 12.0, 1e-9);  // the west wall is beyond range
  EXPECT_NEAR(scanner.CastRay({11.0, 3.0}, std::numbers::pi), 10.0, 0.051);
}

TEST(LaserScanner, NoWallWithinRangeReadsMaxRangeWithZeroQuality) {
  const OccupancyGrid grid = Hall();
  const LaserScanner scanner(grid, Exact());
  Rng rng(1);
  // Facing west from x = 15: the west wall is 14 m away, beyond the 12 m range.
  const LaserReadings scan = scanner.Scan({15.0, 3.0}, std::numbers::pi, rng);
  EXPECT_FLOAT_EQ(scan.ranges_m[90], 12.0f);
  EXPECT_FLOAT_EQ(scan.qualities[90], 0.0f);
  EXPECT_GT(scan.qualities[0], 10.0f);  // the side walls are close and return well
}

TEST(LaserScanner, QualityDropsWithRangeBelowThePapersCutNearMaxRange) {
  const OccupancyGrid grid = Hall();
  ScanOptions options = Exact();
  options.range_max_m = 15.0;
  const LaserScanner scanner(grid, options);
  Rng rng(3);
  const double near = scanner.Scan({17.0, 3.0}, 0.0, rng).qualities[90];  // 2 m
  const double far = scanner.Scan({5.0, 3.0}, 0.0, rng).qualities[90];    // 14 m of 15
  EXPECT_GT(near, 80.0);
  EXPECT_LT(far, 20.0);
  EXPECT_LT(far, near);
}

TEST(LaserScanner, BadBeamsFallBelowTheCutAtTheirRate) {
  const OccupancyGrid grid = Hall();
  ScanOptions options = Exact();
  options.bad_beam_probability = 0.1;
  const LaserScanner scanner(grid, options);
  Rng rng(5);
  int bad = 0, total = 0;
  for (int k = 0; k < 50; ++k) {
    const LaserReadings scan = scanner.Scan({10.0, 3.0}, 0.0, rng);
    for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
      if (scan.ranges_m[i] >= 12.0f) continue;
      ++total;
      bad += scan.qualities[i] < 10.0f ? 1 : 0;
    }
  }
  EXPECT_NEAR(static_cast<double>(bad) / total, 0.1, 0.02);
}

TEST(LaserScanner, RangeNoiseHasTheConfiguredSpread) {
  const OccupancyGrid grid = Hall();
  ScanOptions options = Exact();
  options.range_noise_m = 0.05;
  const LaserScanner scanner(grid, options);
  Rng rng(7);
  double sum = 0.0, sum2 = 0.0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const double e = scanner.Scan({15.0, 3.0}, 0.0, rng).ranges_m[90] - scanner.CastRay({15.0, 3.0}, 0.0);
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.005);
}

TEST(LaserScanner, FieldOfViewAndStepSetTheBeams) {
  const OccupancyGrid grid = Hall();
  ScanOptions options = Exact();
  options.angle_min_deg = -180.0;
  options.angle_max_deg = 179.0;
  options.angle_increment_deg = 1.0;
  const LaserScanner scanner(grid, options);
  EXPECT_EQ(scanner.num_beams(), 360);
  Rng rng(1);
  const LaserReadings scan = scanner.Scan({15.0, 3.0}, 90.0 * kDegree, rng);
  // Beam 270 points at +90° from a heading of +90°: west, 14 m, no return.
  EXPECT_FLOAT_EQ(scan.ranges_m[270], 12.0f);
  EXPECT_NEAR(scan.ranges_m[90], 4.0, 0.051);  // -90° from north: east
}

TEST(ScanOptions, ValidateNamesTheBrokenRule) {
  ScanOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.angle_increment_deg = 0.0;
  EXPECT_NE(o.Validate().message().find("angle_increment_deg"), std::string::npos);
  o = ScanOptions{};
  o.angle_min_deg = 10.0;
  o.angle_max_deg = -10.0;
  EXPECT_NE(o.Validate().message().find("angle_min_deg"), std::string::npos);
  o = ScanOptions{};
  o.bad_beam_probability = 1.5;
  EXPECT_NE(o.Validate().message().find("bad_beam_probability"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
