// Also the check that the shipped model (data/junction_model.yml.gz) loads and classifies.
#include "service/mapping/junctions/junction_classifier_factory.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::mapping::junctions {
namespace {

std::filesystem::path ShippedModel() {
  const char* source = std::getenv("PLACEGRAPH_SOURCE_DIR");
  return std::filesystem::path(source != nullptr ? source : ".") / kShippedJunctionModel;
}

// A 180° 1° 12 m scan (quality 50) of a robot in the middle of a 2 m corridor, half a metre
// before the centre of a junction with 2 m wide side corridors (open as asked), `ahead_m`
// from a wall across.
core::Scan CorridorScan(double ahead_m, bool open_left, bool open_right) {
  core::Scan scan;
  scan.angle_min_rad = static_cast<float>(-std::numbers::pi / 2);
  scan.angle_increment_rad = static_cast<float>(std::numbers::pi / 180);
  scan.range_max_m = 12.f;
  for (int deg = -90; deg <= 90; ++deg) {
    const double a = deg * std::numbers::pi / 180;
    const double c = std::cos(a), s = std::sin(a);
    double r = 12.0;
    if (c > 1e-9) r = std::min(r, ahead_m / c);  // the wall across
    if (std::abs(s) > 1e-9) {
      const double side = 1.0 / std::abs(s);      // the side wall 1 m away ...
      const double x = side * c;                  // ... reached this far ahead
      const bool open = s > 0 ? open_left : open_right;
      if (!(open && x > -0.5 && x < 1.5)) r = std::min(r, side);
    }
    scan.ranges_m.push_back(static_cast<float>(r));
    scan.qualities.push_back(50.f);
  }
  return scan;
}

TEST(CreateJunctionClassifier, TheShippedModelLoadsAndClassifies) {
  JunctionClassifierOptions options;
  options.model_path = ShippedModel().string();
  auto classifier = CreateJunctionClassifier(options);
  ASSERT_TRUE(classifier.ok()) << classifier.status().ToString();
  EXPECT_EQ(*(*classifier)->Classify(CorridorScan(20.0, false, false)), core::JunctionType::kNone);
  EXPECT_EQ(*(*classifier)->Classify(CorridorScan(1.5, false, false)), core::JunctionType::kEnd);
  EXPECT_EQ(*(*classifier)->Classify(CorridorScan(1.5, true, true)), core::JunctionType::kT);
  EXPECT_EQ(*(*classifier)->Classify(CorridorScan(1.5, true, false)), core::JunctionType::kL);
}

TEST(CreateJunctionClassifier, AMissingModelIsNotFound) {
  JunctionClassifierOptions options;
  options.model_path = "/nonexistent/junction_model.yml.gz";
  EXPECT_EQ(CreateJunctionClassifier(options).status().code(), ErrorCode::kNotFound);
}

TEST(JunctionClassifierOptions, ValidateNamesTheBrokenRule) {
  JunctionClassifierOptions options;
  options.model_path.clear();
  EXPECT_NE(options.Validate().message().find("model_path"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::junctions
