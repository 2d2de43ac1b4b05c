#include "service/ingest/validation.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

namespace placegraph::ingest {
namespace {

using core::RejectReason;

core::Keyframe GoodKeyframe() {
  core::Keyframe k;
  k.map_id = "floor-1";
  k.robot_id = "robot-1";
  k.keyframe_id = 7;
  k.pose = core::Pose::Planar(1.0, 2.0, 0.5);
  k.landmark_ids = {1, 2, 3};
  return k;
}

core::DetectionSet GoodDetections() {
  core::DetectionSet d;
  d.map_id = "floor-1";
  d.robot_id = "robot-1";
  d.keyframe_id = 7;
  core::Detection det;
  det.class_id = 79;
  det.confidence = 1.0f;
  d.detections = {det};
  return d;
}

RejectReason ReasonOf(const std::optional<Rejection>& r) {
  return r ? r->reason : RejectReason::kNone;
}

const ValidationOptions kOptions;

TEST(ValidateKeyframe, GoodKeyframePasses) {
  EXPECT_FALSE(ValidateKeyframe(GoodKeyframe(), kOptions).has_value());
}

TEST(ValidateKeyframe, NanAnywhereInPoseIsRefused) {
  for (int field = 0; field < 7; ++field) {
    core::Keyframe k = GoodKeyframe();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    switch (field) {
      case 0: k.pose.translation.x() = nan; break;
      case 1: k.pose.translation.y() = nan; break;
      case 2: k.pose.translation.z() = nan; break;
      case 3: k.pose.rotation.w() = nan; break;
      case 4: k.pose.rotation.x() = nan; break;
      case 5: k.pose.rotation.y() = nan; break;
      case 6: k.pose.rotation.z() = nan; break;
    }
    EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kNonFinitePose) << field;
  }
}

TEST(ValidateKeyframe, InfinityIsRefused) {
  core::Keyframe k = GoodKeyframe();
  k.pose.translation.y() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kNonFinitePose);
}

TEST(ValidateKeyframe, APositionFarBeyondAnyBuildingIsRefused) {
  core::Keyframe k = GoodKeyframe();
  k.pose.translation.x() = -2e9;  // finite, but no 32-bit grid cell holds it
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kPoseOutOfRange);
  k.pose.translation.x() = -9.9e5;
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kNone);
}

TEST(ValidateKeyframe, QuaternionNormOffByMoreThanToleranceIsRefused) {
  core::Keyframe k = GoodKeyframe();
  k.pose.rotation = Eigen::Quaterniond(1.0011, 0, 0, 0);
  auto r = ValidateKeyframe(k, kOptions);
  EXPECT_EQ(ReasonOf(r), RejectReason::kBadQuaternion);
  EXPECT_NE(r->message.find("norm"), std::string::npos);
}

TEST(ValidateKeyframe, QuaternionNormWithinTolerancePasses) {
  core::Keyframe k = GoodKeyframe();
  k.pose.rotation = Eigen::Quaterniond(1.0009, 0, 0, 0);
  EXPECT_FALSE(ValidateKeyframe(k, kOptions).has_value());
}

TEST(ValidateKeyframe, EmptyOrLongRobotIdIsRefused) {
  core::Keyframe k = GoodKeyframe();
  k.robot_id = "";
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kBadRobotId);
  k.robot_id = std::string(65, 'r');
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kBadRobotId);
  k.robot_id = std::string(64, 'r');
  EXPECT_FALSE(ValidateKeyframe(k, kOptions).has_value());
}

TEST(ValidateKeyframe, EmptyOrLongMapIdIsRefused) {
  core::Keyframe k = GoodKeyframe();
  k.map_id = "";
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kBadMapId);
  k.map_id = std::string(65, 'm');
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kBadMapId);
  k.map_id = std::string(64, 'm');
  EXPECT_FALSE(ValidateKeyframe(k, kOptions).has_value());
}

TEST(ValidateKeyframe, MoreThanMaxLandmarksIsRefused) {
  core::Keyframe k = GoodKeyframe();
  k.landmark_ids.assign(100001, 5);
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kTooManyLandmarks);
  k.landmark_ids.assign(100000, 5);
  EXPECT_FALSE(ValidateKeyframe(k, kOptions).has_value());
}

TEST(ValidateKeyframe, DescriptorsMustBe32BytesPerLandmark) {
  core::Keyframe k = GoodKeyframe();
  k.descriptors.assign(3 * 32 - 1, 0);
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kBadDescriptors);
  k.descriptors.assign(3 * 32, 0);
  EXPECT_FALSE(ValidateKeyframe(k, kOptions).has_value());
}

TEST(ValidateDetections, GoodDetectionsPass) {
  EXPECT_FALSE(ValidateDetections(GoodDetections(), kOptions).has_value());
}

TEST(ValidateDetections, MoreThanMaxDetectionsIsRefused) {
  core::DetectionSet d = GoodDetections();
  d.detections.assign(1001, d.detections[0]);
  EXPECT_EQ(ReasonOf(ValidateDetections(d, kOptions)), RejectReason::kTooManyDetections);
  d.detections.resize(1000);
  EXPECT_FALSE(ValidateDetections(d, kOptions).has_value());
}

TEST(ValidateDetections, ClassIdOutsideTheClassListIsRefused) {
  core::DetectionSet d = GoodDetections();
  d.detections[0].class_id = 80;
  auto r = ValidateDetections(d, kOptions);
  EXPECT_EQ(ReasonOf(r), RejectReason::kBadClassId);
  EXPECT_NE(r->message.find("80"), std::string::npos);
}

TEST(ValidateDetections, ConfidenceOutsideUnitIntervalIsRefused) {
  for (float c : {-0.01f, 1.01f, std::numeric_limits<float>::quiet_NaN()}) {
    core::DetectionSet d = GoodDetections();
    d.detections[0].confidence = c;
    EXPECT_EQ(ReasonOf(ValidateDetections(d, kOptions)), RejectReason::kBadConfidence) << c;
  }
  core::DetectionSet d = GoodDetections();
  d.detections[0].confidence = 0.0f;
  EXPECT_FALSE(ValidateDetections(d, kOptions).has_value());
}

core::Scan GoodScan() {
  core::Scan s;
  s.map_id = "floor-1";
  s.robot_id = "robot-1";
  s.scan_id = 3;
  s.keyframe_id = 7;
  s.range_max_m = 12.f;
  s.angle_min_rad = -1.5f;
  s.angle_increment_rad = 0.01f;
  s.ranges_m = {1.f, 2.f};
  s.qualities = {10.f, 10.f};
  return s;
}

core::LoopClosure GoodLoopClosure() {
  core::LoopClosure l;
  l.map_id = "floor-1";
  l.robot_id = "robot-1";
  l.keyframe_id = 9;
  l.matched_robot_id = "robot-2";
  l.matched_keyframe_id = 4;
  l.score = 0.5f;
  return l;
}

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(ValidateScan, MismatchedQualitiesAreRefused) {
  core::Scan s = GoodScan();
  EXPECT_FALSE(ValidateScan(s, kOptions).has_value());
  s.qualities.pop_back();
  EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadScan);
}

TEST(ValidateScan, ZeroNegativeOrNonFiniteAngleStepIsRefused) {
  for (float step : {0.f, -0.01f, kNan, kInf}) {
    core::Scan s = GoodScan();
    s.angle_increment_rad = step;
    EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadScan) << step;
  }
}

TEST(ValidateScan, NoBeamsIsRefused) {
  core::Scan s = GoodScan();
  s.ranges_m.clear();
  s.qualities.clear();
  EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadScan);
}

TEST(ValidateScan, NonFiniteQualityOrNanRangeIsRefusedButInfiniteRangeIsNoReturn) {
  core::Scan s = GoodScan();
  s.ranges_m[0] = kInf;
  EXPECT_FALSE(ValidateScan(s, kOptions).has_value());
  s.ranges_m[0] = kNan;
  EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadScan);
  s = GoodScan();
  s.qualities[1] = kNan;
  EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadScan);
  s.qualities[1] = -kInf;
  EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadScan);
}

TEST(ValidateScan, IdsBeyondTheStoresIntegerAreRefused) {
  core::Scan s = GoodScan();
  s.keyframe_id = 0;  // no keyframe: allowed
  EXPECT_FALSE(ValidateScan(s, kOptions).has_value());
  s.keyframe_id = uint64_t{1} << 63;
  EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadKeyframeId);
  s = GoodScan();
  s.scan_id = ~uint64_t{0};
  EXPECT_EQ(ReasonOf(ValidateScan(s, kOptions)), RejectReason::kBadKeyframeId);
}

TEST(ValidateCategoryVector, AVectorOfTheMapsLengthSummingToOnePasses) {
  const core::CategoryVector v{"floor-3", "robot-a", 7, 0, {0.5f, 0.25f, 0.25f}};
  EXPECT_FALSE(ValidateCategoryVector(v, 3, {}).has_value());
}

TEST(ValidateCategoryVector, WrongLengthNegativeNanOrBadSumIsRefusedByReason) {
  const auto reason = [](std::vector<float> p, size_t categories) {
    auto r = ValidateCategoryVector({"floor-3", "robot-a", 7, 0, std::move(p)}, categories, {});
    return r ? r->reason : core::RejectReason::kNone;
  };
  EXPECT_EQ(reason({0.5f, 0.5f}, 3), core::RejectReason::kBadCategoryVector);
  EXPECT_EQ(reason({1.5f, -0.5f}, 2), core::RejectReason::kBadCategoryVector);
  EXPECT_EQ(reason({std::nanf(""), 1.f}, 2), core::RejectReason::kBadCategoryVector);
  EXPECT_EQ(reason({0.3f, 0.3f}, 2), core::RejectReason::kBadCategoryVector);
  auto r = ValidateCategoryVector({"floor-3", "robot-a", 7, 0, {0.5f, 0.5f}}, 3, {});
  ASSERT_TRUE(r);
  EXPECT_NE(r->message.find("the map has 3 categories"), std::string::npos) << r->message;
  EXPECT_EQ(ValidateCategoryVector({"floor-3", "robot-a", 0, 0, {1.f}}, 1, {})->reason,
            core::RejectReason::kBadKeyframeId);
}

TEST(ValidateLoopClosure, ScoreOutsideUnitIntervalIsRefused) {
  core::LoopClosure l = GoodLoopClosure();
  EXPECT_FALSE(ValidateLoopClosure(l, kOptions).has_value());
  l.score = 2.f;
  EXPECT_EQ(ReasonOf(ValidateLoopClosure(l, kOptions)), RejectReason::kBadConfidence);
}

TEST(ValidateLoopClosure, AClosureToItsOwnKeyframeIsRefused) {
  core::LoopClosure l = GoodLoopClosure();
  l.matched_robot_id = l.robot_id;
  l.matched_keyframe_id = l.keyframe_id;
  EXPECT_EQ(ReasonOf(ValidateLoopClosure(l, kOptions)), RejectReason::kBadLoopClosure);
  l.matched_keyframe_id = 3;  // an earlier keyframe of the same robot is a loop
  EXPECT_FALSE(ValidateLoopClosure(l, kOptions).has_value());
}

TEST(ValidateLoopClosure, BadMatchedIdsAreRefused) {
  core::LoopClosure l = GoodLoopClosure();
  l.matched_robot_id = "r\x1b";
  EXPECT_EQ(ReasonOf(ValidateLoopClosure(l, kOptions)), RejectReason::kBadRobotId);
  l = GoodLoopClosure();
  l.matched_keyframe_id = uint64_t{1} << 63;
  EXPECT_EQ(ReasonOf(ValidateLoopClosure(l, kOptions)), RejectReason::kBadKeyframeId);
}

TEST(ValidateDetections, NonFiniteBoxOrBearingIsRefused) {
  for (int field = 0; field < 5; ++field) {
    core::DetectionSet d = GoodDetections();
    core::Detection& det = d.detections[0];
    float* fields[] = {&det.bbox_cx, &det.bbox_cy, &det.bbox_w, &det.bbox_h, &det.bearing_rad};
    *fields[field] = field % 2 ? kInf : kNan;
    EXPECT_EQ(ReasonOf(ValidateDetections(d, kOptions)), RejectReason::kBadDetection) << field;
  }
}

TEST(ValidateDetections, NegativeBoxSizeIsRefused) {
  core::DetectionSet d = GoodDetections();
  d.detections[0].bbox_w = -0.1f;
  EXPECT_EQ(ReasonOf(ValidateDetections(d, kOptions)), RejectReason::kBadDetection);
}

TEST(ValidateKeyframe, IdZeroOrBeyondSigned64BitIsRefused) {
  for (uint64_t id : {uint64_t{0}, uint64_t{1} << 63, ~uint64_t{0}}) {
    core::Keyframe k = GoodKeyframe();
    k.keyframe_id = id;
    EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kBadKeyframeId) << id;
  }
  core::Keyframe k = GoodKeyframe();
  k.keyframe_id = (uint64_t{1} << 63) - 1;
  EXPECT_FALSE(ValidateKeyframe(k, kOptions).has_value());
}

TEST(ValidateKeyframe, TrackingStateOutsideTheIdlIsRefused) {
  core::Keyframe k = GoodKeyframe();
  k.tracking = static_cast<core::TrackingState>(7);
  EXPECT_EQ(ReasonOf(ValidateKeyframe(k, kOptions)), RejectReason::kBadTracking);
}

TEST(ValidateIds, OnlyPrintableUtf8Of1To64BytesPasses) {
  const std::string refused[] = {
      std::string(65, 'A'),           // one byte over, never cut
      std::string("m1\0evil", 7),     // embedded NUL
      "r\x1b[31m",                    // ANSI escape
      "r\n1",                         // newline
      "r\xff",                        // not UTF-8
      "r\xc0\xaf",                    // overlong encoding
      "r\xe2\x80\xae" "1",           // right-to-left override
      "r\xc2\x85",                    // C1 next-line
      " r1",                          // leading space
      "r1 ",                          // trailing space
  };
  for (const std::string& id : refused) {
    EXPECT_EQ(ReasonOf(ValidateIds("floor-1", id, kOptions)), RejectReason::kBadRobotId) << id;
    EXPECT_EQ(ReasonOf(ValidateIds(id, "robot-1", kOptions)), RejectReason::kBadMapId) << id;
  }
  for (const std::string id : {std::string(64, 'A'), std::string("caf\xc3\xa9 r\xc3\xb6" "bot"),
                               std::string("\xe6\xa9\x9f\xe5\x99\xa8-1"), std::string("r1/a\\b")}) {
    EXPECT_FALSE(ValidateIds(id, id, kOptions).has_value()) << id;
  }
}

TEST(ValidateIds, TheMessageSaysWhereTheIdBreaksTheRule) {
  auto r = ValidateIds("floor-1", std::string(65, 'A'), kOptions);
  ASSERT_TRUE(r);
  EXPECT_NE(r->message.find("65 bytes"), std::string::npos) << r->message;
  r = ValidateIds("floor-1", "ab\xff", kOptions);
  ASSERT_TRUE(r);
  EXPECT_NE(r->message.find("byte 2 (0xff)"), std::string::npos) << r->message;
}

TEST(ValidationOptions, ValidateNamesTheBrokenRule) {
  ValidationOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.max_landmarks = 200000;
  EXPECT_NE(o.Validate().message().find("max_landmarks"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::ingest
