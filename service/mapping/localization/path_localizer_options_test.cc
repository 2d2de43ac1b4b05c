#include "service/mapping/localization/path_localizer_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace placegraph::mapping::localization {
namespace {

using ::testing::HasSubstr;

TEST(PathLocalizerOptions, DefaultsAreThePapersAndValidate) {
  const PathLocalizerOptions o;
  EXPECT_TRUE(o.Validate().ok());
  EXPECT_EQ(o.gamma1, 0.005);
  EXPECT_EQ(o.gamma2, 0.1);
  EXPECT_EQ(o.f_i, 0.8);
  EXPECT_NEAR(o.turn_gate_rad * 180 / M_PI, 10.0, 1e-9);
}

TEST(PathLocalizerOptions, PaperHasNoGatesButTheTurnsAndValidates) {
  const PathLocalizerOptions o = PathLocalizerOptions::Paper();
  EXPECT_TRUE(o.Validate().ok()) << o.Validate().message();
  EXPECT_TRUE(std::isinf(o.length_gate_m));
  EXPECT_TRUE(std::isinf(o.object_gate_m));
  EXPECT_EQ(o.turn_gate_rad, PathLocalizerOptions{}.turn_gate_rad);
}

TEST(PathLocalizerOptions, FiOutsideZeroOneIsRefusedByName) {
  PathLocalizerOptions o;
  o.f_i = 1.5;
  EXPECT_THAT(o.Validate().message(), HasSubstr("f_i"));
  o.f_i = 0;
  EXPECT_THAT(o.Validate().message(), HasSubstr("f_i"));
}

TEST(PathLocalizerOptions, NanGammaIsRefusedByName) {
  PathLocalizerOptions o;
  o.gamma2 = NAN;
  EXPECT_THAT(o.Validate().message(), HasSubstr("gamma2"));
}

TEST(PathLocalizerOptions, DefaultTopKOverTheMaximumIsRefused) {
  PathLocalizerOptions o;
  o.default_top_k = o.max_top_k + 1;
  EXPECT_THAT(o.Validate().message(), HasSubstr("default_top_k"));
}

TEST(PathLocalizerOptions, ZeroStepsIsRefused) {
  PathLocalizerOptions o;
  o.max_steps = 0;
  EXPECT_THAT(o.Validate().message(), HasSubstr("max_steps"));
}

}  // namespace
}  // namespace placegraph::mapping::localization
