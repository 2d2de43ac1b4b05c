#include "service/mapping/junction_layer/observation_placement.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::mapping::junction_layer {
namespace {

// A 180°/1° scan seeing a wall `ahead_m` straight ahead and nothing elsewhere.
core::Scan ScanWithWallAhead(double ahead_m) {
  core::Scan scan;
  scan.angle_min_rad = static_cast<float>(-std::numbers::pi / 2);
  scan.angle_increment_rad = static_cast<float>(std::numbers::pi / 180);
  scan.range_max_m = 12.f;
  for (int deg = -90; deg <= 90; ++deg) {
    scan.ranges_m.push_back(std::abs(deg) <= 3 ? static_cast<float>(ahead_m) : 12.f);
    scan.qualities.push_back(100.f);
  }
  return scan;
}

TEST(PlaceObservation, AnOpenCorridorAheadPutsItTheLookaheadAhead) {
  const Eigen::Vector2d p = PlaceObservation(ScanWithWallAhead(12.0), {1.0, 2.0}, std::numbers::pi / 2, {});
  EXPECT_NEAR(p.x(), 1.0, 1e-9);
  EXPECT_NEAR(p.y(), 2.0 + 0.6, 1e-9);
}

TEST(PlaceObservation, AWallAheadStopsItShortOfTheWall) {
  EXPECT_NEAR(PlaceObservation(ScanWithWallAhead(1.4), {0, 0}, 0.0, {}).x(), 0.4, 1e-6);
  EXPECT_NEAR(PlaceObservation(ScanWithWallAhead(0.5), {0, 0}, 0.0, {}).x(), 0.0, 1e-9) << "never backwards";
}

TEST(PlaceObservation, ErrorCodesAndNoReturnsAreNoWall) {
  core::Scan scan = ScanWithWallAhead(1.0);
  for (float& r : scan.ranges_m) {
    if (r < 2.f) r = 0.f;  // missing returns reported as 0
  }
  scan.ranges_m[90] = std::numeric_limits<float>::infinity();
  EXPECT_NEAR(PlaceObservation(scan, {0, 0}, 0.0, {}).x(), 0.6, 1e-9);
}

TEST(ObservationPlacementOptions, ValidateNamesTheBrokenRule) {
  ObservationPlacementOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.ahead_sector_deg = 0;
  EXPECT_NE(o.Validate().message().find("ahead_sector_deg"), std::string::npos);
  o = {};
  o.lookahead_m = -1;
  EXPECT_NE(o.Validate().message().find("lookahead_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::junction_layer
