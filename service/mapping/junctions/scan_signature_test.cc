#include "service/mapping/junctions/scan_signature.h"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace placegraph::mapping::junctions {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

// A scan of `count` beams from `min_deg` every `step_deg`, every range `range`, quality 50.
core::Scan MakeScan(double min_deg, double step_deg, int count, float range, float range_max = 12.f) {
  core::Scan scan;
  scan.angle_min_rad = static_cast<float>(min_deg * kDegree);
  scan.angle_increment_rad = static_cast<float>(step_deg * kDegree);
  scan.range_max_m = range_max;
  scan.ranges_m.assign(static_cast<size_t>(count), range);
  scan.qualities.assign(static_cast<size_t>(count), 50.f);
  return scan;
}

// The beam index of angle `deg` in MakeScan(min_deg, step_deg, ...).
size_t Beam(double deg, double min_deg, double step_deg) { return static_cast<size_t>(std::lround((deg - min_deg) / step_deg)); }

ScanSignatureOptions FiveBins() {
  ScanSignatureOptions o;
  o.num_bins = 5;  // centres at -72, -36, 0, 36, 72 degrees
  return o;
}

TEST(ScanSignature, AnalogIsRangeOverTwelveMetres) {
  Result<std::vector<float>> s = ScanSignature(MakeScan(-90, 1, 181, 3.f), ScanSignatureOptions{});
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  ASSERT_EQ(s->size(), 50u);
  for (const float d : *s) EXPECT_NEAR(d, 0.25f, 1e-6);
}

TEST(ScanSignature, BinaryIsFreeBeyondFourMetres) {
  core::Scan scan = MakeScan(-90, 1, 181, 3.f);
  for (int deg = -20; deg <= 20; ++deg) scan.ranges_m[Beam(deg, -90, 1)] = 6.f;
  ScanSignatureOptions o = FiveBins();
  o.feature = SignatureFeature::kBinary;
  Result<std::vector<float>> s = ScanSignature(scan, o);
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  EXPECT_EQ(*s, (std::vector<float>{0, 0, 1, 0, 0}));
}

TEST(ScanSignature, RangeMaxAndBeyondReadAsOpenSpace) {
  // A 5.6 m scanner that sees nothing ahead: open space, not a wall at 5.6 m.
  core::Scan scan = MakeScan(-90, 1, 181, 2.f, 5.6f);
  scan.ranges_m[Beam(0, -90, 1)] = 5.6f;
  scan.qualities[Beam(0, -90, 1)] = 0.f;  // a no-return's quality does not matter
  scan.ranges_m[Beam(36, -90, 1)] = std::numeric_limits<float>::infinity();
  scan.ranges_m[Beam(72, -90, 1)] = 30.f;
  Result<std::vector<float>> s = ScanSignature(scan, FiveBins());
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  EXPECT_NEAR((*s)[2], 1.f, 1e-4);
  EXPECT_NEAR((*s)[3], 1.f, 1e-4);
  EXPECT_NEAR((*s)[4], 1.f, 1e-4);
  EXPECT_NEAR((*s)[0], 2.f / 12.f, 1e-6);
}

TEST(ScanSignature, GapsAreFilledByLinearInterpolation) {
  // Beams -10..10 missing (NaN, negative, zero, below min range, weak): the bin centre at 0
  // interpolates between 2 m at -11 and 4 m at +11.
  core::Scan scan = MakeScan(-90, 1, 181, 2.f);
  for (int deg = 11; deg <= 90; ++deg) scan.ranges_m[Beam(deg, -90, 1)] = 4.f;
  for (int deg = -10; deg <= 10; ++deg) {
    const size_t i = Beam(deg, -90, 1);
    switch ((deg + 10) % 5) {
      case 0: scan.ranges_m[i] = std::numeric_limits<float>::quiet_NaN(); break;
      case 1: scan.ranges_m[i] = -1.f; break;
      case 2: scan.ranges_m[i] = 0.f; break;
      case 3: scan.ranges_m[i] = 0.02f; break;  // below the 0.05 m minimum range
      default: scan.qualities[i] = 9.f; break;  // below the quality cut of 10
    }
  }
  Result<std::vector<float>> s = ScanSignature(scan, FiveBins());
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  EXPECT_NEAR((*s)[2] * 12.f, 3.f, 1e-4);
}

TEST(ScanSignature, WeakReadingsAreDiscarded) {
  // A weak echo at 1 m in the middle of a 5 m wall is not a wall at 1 m.
  core::Scan scan = MakeScan(-90, 1, 181, 5.f);
  scan.ranges_m[Beam(0, -90, 1)] = 1.f;
  scan.qualities[Beam(0, -90, 1)] = 3.f;
  Result<std::vector<float>> s = ScanSignature(scan, FiveBins());
  ASSERT_TRUE(s.ok()) << s.status().ToString();
  EXPECT_NEAR((*s)[2] * 12.f, 5.f, 1e-4);
}

TEST(ScanSignature, EmptyQualitiesMeanTheScannerReportsNone) {
  core::Scan scan = MakeScan(-90, 1, 181, 3.f);
  scan.qualities.clear();
  EXPECT_TRUE(ScanSignature(scan, FiveBins()).ok());
}

TEST(ScanSignature, OtherFieldsOfViewGiveTheSameSignature) {
  // The same world (2 m left, 6 m right of the heading) seen by a 180°, a 270° and two 360°
  // scanners (one starting at -180°, one at 0° going round), with different beam spacings.
  auto world = [](double deg) { return deg > 0.0 ? 2.f : 6.f; };
  struct Model {
    double min_deg, step_deg;
    int count;
  };
  std::vector<std::vector<float>> signatures;
  for (const Model m : {Model{-90, 1, 181}, Model{-135, 270.0 / 725, 726}, Model{-180, 0.5, 720}, Model{0, 1, 360}}) {
    core::Scan scan = MakeScan(m.min_deg, m.step_deg, m.count, 0.f);
    for (int i = 0; i < m.count; ++i) {
      double deg = std::remainder(m.min_deg + i * m.step_deg, 360.0);
      scan.ranges_m[static_cast<size_t>(i)] = world(deg);
    }
    Result<std::vector<float>> s = ScanSignature(scan, FiveBins());
    ASSERT_TRUE(s.ok()) << s.status().ToString();
    signatures.push_back(*s);
  }
  const std::vector<float> expected{6.f / 12, 6.f / 12, 0.f, 2.f / 12, 2.f / 12};
  for (const auto& s : signatures) {
    for (size_t b = 0; b < 5; ++b) {
      if (b != 2) {
        EXPECT_NEAR(s[b], expected[b], 1e-5) << "bin " << b;
      }
    }
  }
}

TEST(ScanSignature, TooFewUsableBeamsIsInvalidArgument) {
  core::Scan scan = MakeScan(-90, 1, 181, std::numeric_limits<float>::quiet_NaN());
  for (int deg = -90; deg <= 90; deg += 3) scan.ranges_m[Beam(deg, -90, 1)] = 3.f;  // a third usable
  Result<std::vector<float>> s = ScanSignature(scan, ScanSignatureOptions{});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(s.status().message().find("usable beams"), std::string::npos) << s.status().message();
}

TEST(ScanSignature, ScanFacingAwayFromTheSectorIsInvalidArgument) {
  // A 90° scanner looking backwards has no beam in -90°..90°.
  EXPECT_FALSE(ScanSignature(MakeScan(135, 1, 91, 3.f), ScanSignatureOptions{}).ok());
}

TEST(ScanSignature, BrokenGeometryIsInvalidArgument) {
  core::Scan zero_step = MakeScan(-90, 1, 181, 3.f);
  zero_step.angle_increment_rad = 0.f;
  EXPECT_EQ(ScanSignature(zero_step, {}).status().code(), ErrorCode::kInvalidArgument);
  core::Scan bad_qualities = MakeScan(-90, 1, 181, 3.f);
  bad_qualities.qualities.pop_back();
  EXPECT_EQ(ScanSignature(bad_qualities, {}).status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(ScanSignature(MakeScan(-180, 1, 400, 3.f), {}).status().code(), ErrorCode::kInvalidArgument);
  core::Scan no_range = MakeScan(-90, 1, 181, 3.f, 0.f);
  EXPECT_EQ(ScanSignature(no_range, {}).status().code(), ErrorCode::kInvalidArgument);
}

TEST(ScanSignatureOptions, ValidateNamesTheBrokenRule) {
  ScanSignatureOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.num_bins = 1;
  EXPECT_NE(o.Validate().message().find("num_bins"), std::string::npos);
  o = {};
  o.sector_min_deg = 90.0;
  EXPECT_NE(o.Validate().message().find("sector"), std::string::npos);
  o = {};
  o.binary_free_m = 20.0;
  EXPECT_NE(o.Validate().message().find("binary_free_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping::junctions
