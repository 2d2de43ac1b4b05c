#include "client/sim/scanner_models.h"

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

TEST(ScannerModels, UrgHas726BeamsOver270Degrees) {
  const OccupancyGrid grid = testing::SolidGrid(10, 10);
  const ScannerModel urg = Urg270();
  EXPECT_EQ(LaserScanner(grid, urg.scan).num_beams(), 726);
  EXPECT_EQ(LaserScanner(grid, Sick180().scan).num_beams(), 181);
  EXPECT_EQ(LaserScanner(grid, Lidar360().scan).num_beams(), 720);
  for (const ScannerModel& m : StandardScannerModels()) {
    EXPECT_TRUE(m.scan.Validate().ok()) << m.name;
    EXPECT_TRUE(m.dropouts.Validate().ok()) << m.name;
  }
}

TEST(ApplyDropouts, DropsReturnsInRunsAndKeepsNoReturns) {
  LaserReadings readings;
  readings.ranges_m.assign(2000, 3.f);
  readings.qualities.assign(2000, 50.f);
  for (size_t i = 0; i < 2000; i += 2) readings.ranges_m[i] = 5.6f;  // no return
  DropoutOptions options = Urg270().dropouts;
  Rng rng(1);
  ApplyDropouts(options, 5.6, readings, rng);
  EXPECT_TRUE(readings.qualities.empty());  // the URG model reports no qualities
  int dropped = 0;
  for (size_t i = 0; i < 2000; ++i) {
    if (i % 2 == 0) {
      EXPECT_EQ(readings.ranges_m[i], 5.6f);
    } else {
      dropped += readings.ranges_m[i] == 0.f ? 1 : 0;
    }
  }
  EXPECT_GT(dropped, 20);
  EXPECT_LT(dropped, 300);
}

TEST(ApplyDropouts, RunsSpanNeighbouringBeams) {
  LaserReadings readings;
  readings.ranges_m.assign(5000, 3.f);
  DropoutOptions options;
  options.run_start_probability = 0.01;
  options.max_run_beams = 10;
  Rng rng(2);
  ApplyDropouts(options, 5.6, readings, rng);
  int longest = 0, run = 0;
  for (const float r : readings.ranges_m) {
    run = r == 0.f ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  EXPECT_GE(longest, 5);
}

TEST(DropoutOptions, ValidateNamesTheBrokenRule) {
  DropoutOptions o;
  o.max_run_beams = 0;
  EXPECT_NE(o.Validate().message().find("max_run_beams"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
