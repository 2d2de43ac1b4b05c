#include "service/transport/fastdds/conversions.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/fastdds/test_messages.h"

namespace placegraph::transport::fastdds {
namespace {

using ::testing::HasSubstr;

TEST(KeyframeConversion, RoundTripKeepsEveryField) {
  const core::Keyframe keyframe = testing::MakeKeyframe(17, 200);
  msg::Keyframe wire;
  ASSERT_TRUE(ToWire(keyframe, wire).ok());
  core::Keyframe back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  testing::ExpectSameKeyframe(keyframe, back);
}

TEST(KeyframeConversion, RobotIdOverSixtyFourCharactersIsRefusedNamingFieldAndBound) {
  core::Keyframe keyframe = testing::MakeKeyframe(1, 0);
  keyframe.robot_id = std::string(65, 'r');
  msg::Keyframe wire;
  const Status status = ToWire(keyframe, wire);
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("Keyframe.robot_id"));
  EXPECT_THAT(status.message(), HasSubstr("at most 64"));
}

TEST(KeyframeConversion, SixtyFourCharacterIdFits) {
  core::Keyframe keyframe = testing::MakeKeyframe(1, 0);
  keyframe.map_id = std::string(64, 'm');
  msg::Keyframe wire;
  ASSERT_TRUE(ToWire(keyframe, wire).ok());
  core::Keyframe back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  EXPECT_EQ(back.map_id, keyframe.map_id);
}

TEST(KeyframeConversion, TooManyLandmarksAreRefused) {
  core::Keyframe keyframe = testing::MakeKeyframe(1, 0);
  keyframe.landmark_ids.assign(100001, 5);
  msg::Keyframe wire;
  const Status status = ToWire(keyframe, wire);
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("Keyframe.landmark_ids has 100001 elements"));
}

TEST(KeyframeConversion, IdWithNulCharacterIsRefused) {
  core::Keyframe keyframe = testing::MakeKeyframe(1, 0);
  keyframe.robot_id = std::string("rob\0ot", 6);
  msg::Keyframe wire;
  EXPECT_EQ(ToWire(keyframe, wire).code(), ErrorCode::kInvalidArgument);
}

TEST(KeyframeConversion, TrackingStateOutsideTheIdlIsRefusedFromTheWire) {
  msg::Keyframe wire;
  wire.tracking(static_cast<msg::TrackingState>(7));
  core::Keyframe back;
  const Status status = FromWire(wire, back);
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("Keyframe.tracking has value 7"));
}

TEST(RejectConversion, MessageOverTwoHundredFiftySixCharactersIsRefused) {
  core::Reject reject;
  reject.map_id = "floor-3";
  reject.robot_id = "robot-a";
  reject.message = std::string(257, 'x');
  msg::Reject wire;
  const Status status = ToWire(reject, wire);
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("Reject.message has 257 characters"));
}

TEST(RejectConversion, ReasonOutsideTheIdlIsRefusedFromTheWire) {
  msg::Reject wire;
  wire.reason(static_cast<msg::RejectReason>(core::kRejectReasonCount));
  core::Reject back;
  EXPECT_EQ(FromWire(wire, back).code(), ErrorCode::kInvalidArgument);
}

TEST(MapEventConversion, RoundTripKeepsEveryField) {
  core::MapEvent event{"floor-3",
                       12,
                       core::EntityKind::kJunction,
                       8,
                       core::EventKind::kMerged,
                       5,
                       "junction 8 merged into 5"};
  msg::MapEvent wire;
  ASSERT_TRUE(ToWire(event, wire).ok());
  core::MapEvent back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  EXPECT_EQ(back.map_id, event.map_id);
  EXPECT_EQ(back.sequence_number, 12u);
  EXPECT_EQ(back.entity, core::EntityKind::kJunction);
  EXPECT_EQ(back.entity_id, 8u);
  EXPECT_EQ(back.kind, core::EventKind::kMerged);
  EXPECT_EQ(back.merged_into_id, 5u);
  EXPECT_EQ(back.detail, event.detail);
}

TEST(MapQueryConversion, ReplyRoundTripKeepsStatusCorrelationAndContent) {
  core::MapQueryReply reply = testing::MakeMapQueryReply(3);
  reply.status = NotFound("map 'floor-9' does not exist");
  msg::MapQueryReply wire;
  ASSERT_TRUE(ToWire(reply, Correlation{"client-1", 77}, wire).ok());
  EXPECT_EQ(CorrelationOf(wire.header()).client_id, "client-1");
  EXPECT_EQ(CorrelationOf(wire.header()).sequence_number, 77u);
  core::MapQueryReply back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  testing::ExpectSameMapQueryReply(reply, back);
}

TEST(MapQueryConversion, OverLongRobotIdInsideAPlaceNamesItsPosition) {
  core::MapQueryReply reply = testing::MakeMapQueryReply(2);
  reply.places[1].robots[4] = std::string(70, 'r');
  msg::MapQueryReply wire;
  const Status status = ToWire(reply, Correlation{"c", 1}, wire);
  EXPECT_EQ(status.code(), ErrorCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("MapQueryReply.places[1]: PlaceInfo.robots[4]"));
}

TEST(ReplyStatusConversion, LongMessageIsCutToTheIdlBound) {
  core::RouteReply reply;
  reply.status = Internal(std::string(300, 'e'));
  msg::RouteReply wire;
  ASSERT_TRUE(ToWire(reply, Correlation{"c", 1}, wire).ok());
  core::RouteReply back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  EXPECT_EQ(back.status.code(), ErrorCode::kInternal);
  EXPECT_EQ(back.status.message(), std::string(256, 'e'));
}

TEST(ReplyStatusConversion, UnknownErrorCodeBecomesInternal) {
  msg::LocalizeReply wire;
  wire.header().error(static_cast<msg::ErrorCode>(40));
  wire.header().message() = "from the future";
  core::LocalizeReply back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  EXPECT_EQ(back.status.code(), ErrorCode::kInternal);
  EXPECT_THAT(back.status.message(), HasSubstr("unknown error code 40"));
}

TEST(LocalizeConversion, RequestRoundTripKeepsStepsAndObjects) {
  core::LocalizeRequest request;
  request.map_id = "floor-3";
  request.robot_id = "robot-a";
  request.max_hypotheses = 4;
  core::ObservedStep step;
  step.junction = core::JunctionType::kT;
  step.turn_rad = 1.5f;
  step.travelled_m = 12.25f;
  step.objects.push_back({56, -0.5f, 3.0f, -1});
  request.steps.push_back(step);
  msg::LocalizeRequest wire;
  ASSERT_TRUE(ToWire(request, Correlation{"c", 2}, wire).ok());
  core::LocalizeRequest back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  ASSERT_EQ(back.steps.size(), 1u);
  EXPECT_EQ(back.steps[0].junction, core::JunctionType::kT);
  EXPECT_EQ(back.steps[0].travelled_m, 12.25f);
  ASSERT_EQ(back.steps[0].objects.size(), 1u);
  EXPECT_EQ(back.steps[0].objects[0].visibility, -1);
  EXPECT_EQ(back.steps[0].objects[0].d_e_m, -0.5f);
  EXPECT_EQ(back.max_hypotheses, 4u);
}

TEST(LocalizeConversion, TooManyStepsAreRefused) {
  core::LocalizeRequest request;
  request.steps.resize(65);
  msg::LocalizeRequest wire;
  const Status status = ToWire(request, Correlation{"c", 1}, wire);
  EXPECT_THAT(status.message(), HasSubstr("LocalizeRequest.steps has 65 elements"));
}

TEST(RouteConversion, RequestRoundTripKeepsEveryField) {
  core::RouteRequest request{
      "floor-3", "robot-a", core::NodeKind::kJunction, 4, core::NodeKind::kPlace, 9, 72, false};
  msg::RouteRequest wire;
  ASSERT_TRUE(ToWire(request, Correlation{"c", 3}, wire).ok());
  core::RouteRequest back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  EXPECT_EQ(back.from_kind, core::NodeKind::kJunction);
  EXPECT_EQ(back.from_id, 4u);
  EXPECT_EQ(back.to_kind, core::NodeKind::kPlace);
  EXPECT_EQ(back.to_id, 9u);
  EXPECT_EQ(back.to_class, 72);
  EXPECT_FALSE(back.avoid_blocked);
}

TEST(RouteConversion, InstructionOverTheIdlBoundIsRefused) {
  core::RouteReply reply;
  reply.steps.push_back({core::NodeKind::kPlace, 1, 0, 0, 0, std::string(129, 'i')});
  msg::RouteReply wire;
  const Status status = ToWire(reply, Correlation{"c", 1}, wire);
  EXPECT_THAT(status.message(), HasSubstr("RouteReply.steps[0]: RouteStep.instruction"));
}

TEST(RequestHeaderConversion, ClientIdOverSixtyFourCharactersIsRefused) {
  core::MapQueryRequest request;
  msg::MapQueryRequest wire;
  EXPECT_EQ(ToWire(request, Correlation{std::string(65, 'c'), 1}, wire).code(),
            ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace placegraph::transport::fastdds
