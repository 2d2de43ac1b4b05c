#include "service/mapping/localization/localize_request_validation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace placegraph::mapping::localization {
namespace {

using core::JunctionType;
using core::LocalizeError;
using ::testing::HasSubstr;

core::LocalizeRequest TwoSteps() {
  core::LocalizeRequest r;
  r.first_node_detected = true;
  r.first_junction = JunctionType::kT;
  r.steps.resize(2);
  r.steps[0] = {JunctionType::kL, 1.57f, 10.f, {{1, 0.5f, 3.f, 0}}};
  r.steps[1] = {JunctionType::kNone, 0.f, 4.f, {}};
  return r;
}

TEST(ValidateLocalizeRequest, AWellFormedPathPasses) {
  EXPECT_EQ(ValidateLocalizeRequest(TwoSteps(), {}).error, LocalizeError::kNone);
}

TEST(ValidateLocalizeRequest, NoStepsIsAnEmptyPath) {
  core::LocalizeRequest r = TwoSteps();
  r.steps.clear();
  const RequestCheck c = ValidateLocalizeRequest(r, {});
  EXPECT_EQ(c.error, LocalizeError::kEmptyPath);
  EXPECT_THAT(c.status.message(), HasSubstr("no steps"));
}

TEST(ValidateLocalizeRequest, NoNodeAtAllIsAnEmptyPath) {
  core::LocalizeRequest r;
  r.steps.push_back({JunctionType::kNone, 0.f, 4.f, {}});
  EXPECT_EQ(ValidateLocalizeRequest(r, {}).error, LocalizeError::kEmptyPath);
}

TEST(ValidateLocalizeRequest, MoreStepsThanAllowedIsTooLong) {
  PathLocalizerOptions o;
  o.max_steps = 1;
  const RequestCheck c = ValidateLocalizeRequest(TwoSteps(), o);
  EXPECT_EQ(c.error, LocalizeError::kTooLong);
  EXPECT_THAT(c.status.message(), HasSubstr("at most 1"));
}

TEST(ValidateLocalizeRequest, NanLengthIsABadValue) {
  core::LocalizeRequest r = TwoSteps();
  r.steps[1].travelled_m = std::numeric_limits<float>::quiet_NaN();
  const RequestCheck c = ValidateLocalizeRequest(r, {});
  EXPECT_EQ(c.error, LocalizeError::kBadValue);
  EXPECT_THAT(c.status.message(), HasSubstr("step 1: travelled_m"));
}

TEST(ValidateLocalizeRequest, NegativeLengthIsABadValue) {
  core::LocalizeRequest r = TwoSteps();
  r.steps[0].travelled_m = -1.f;
  EXPECT_EQ(ValidateLocalizeRequest(r, {}).error, LocalizeError::kBadValue);
}

TEST(ValidateLocalizeRequest, InfiniteTurnOrObjectDistanceIsABadValue) {
  core::LocalizeRequest r = TwoSteps();
  r.steps[0].turn_rad = std::numeric_limits<float>::infinity();
  EXPECT_EQ(ValidateLocalizeRequest(r, {}).error, LocalizeError::kBadValue);
  r = TwoSteps();
  r.steps[0].objects[0].d_n_m = -std::numeric_limits<float>::infinity();
  EXPECT_THAT(ValidateLocalizeRequest(r, {}).status.message(), HasSubstr("object 0"));
}

TEST(ValidateLocalizeRequest, TypeOutOfRangeIsABadValue) {
  core::LocalizeRequest r = TwoSteps();
  r.steps[0].junction = static_cast<JunctionType>(9);
  EXPECT_EQ(ValidateLocalizeRequest(r, {}).error, LocalizeError::kBadValue);
}

TEST(ValidateLocalizeRequest, NoTypeBeforeTheLastStepIsABadValue) {
  core::LocalizeRequest r = TwoSteps();
  r.steps[0].junction = JunctionType::kNone;
  EXPECT_THAT(ValidateLocalizeRequest(r, {}).status.message(), HasSubstr("last step only"));
}

TEST(ValidateLocalizeRequest, DetectedFirstNodeNeedsItsType) {
  core::LocalizeRequest r = TwoSteps();
  r.first_junction = JunctionType::kNone;
  EXPECT_EQ(ValidateLocalizeRequest(r, {}).error, LocalizeError::kBadValue);
}

}  // namespace
}  // namespace placegraph::mapping::localization
