#include "service/mapping/routing/route_options.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace placegraph::mapping::routing {
namespace {

using ::testing::HasSubstr;

TEST(RouteOptions, DefaultsValidate) { EXPECT_TRUE(RouteOptions{}.Validate().ok()); }

TEST(RouteOptions, ZeroSpeedIsRefusedByName) {
  RouteOptions o;
  o.nominal_speed_mps = 0;
  EXPECT_THAT(o.Validate().message(), HasSubstr("nominal_speed_mps"));
}

TEST(RouteOptions, TurnOverUTurnIsRefused) {
  RouteOptions o;
  o.turn_threshold_rad = 3.0;
  EXPECT_THAT(o.Validate().message(), HasSubstr("turn_threshold_rad"));
}

}  // namespace
}  // namespace placegraph::mapping::routing
