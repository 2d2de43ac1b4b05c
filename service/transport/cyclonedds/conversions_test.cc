// Core <-> Cyclone C type conversions without DDS: round trips, and every bound refused by name.
#include "service/transport/cyclonedds/conversions.h"

#include <cstring>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/transport/fastdds/test_messages.h"

namespace placegraph::transport::cyclonedds {
namespace {

using ::testing::HasSubstr;
namespace messages = fastdds::testing;

template <typename Core, typename Wire>
Core RoundTrip(const Core& in) {
  Wire wire{};
  WireBuffers buffers;
  Status to = ToWire(in, wire, buffers);
  EXPECT_TRUE(to.ok()) << to.ToString();
  Core out;
  Status from = FromWire(wire, out);
  EXPECT_TRUE(from.ok()) << from.ToString();
  return out;
}

TEST(CycloneConversions, KeyframeRoundTripsFieldForField) {
  const core::Keyframe keyframe = messages::MakeKeyframe(42, 50);
  messages::ExpectSameKeyframe(keyframe, RoundTrip<core::Keyframe, placegraph_msg_Keyframe>(keyframe));
}

TEST(CycloneConversions, KeyframeLendsItsBuffersInsteadOfCopying) {
  const core::Keyframe keyframe = messages::MakeKeyframe(42, 50);
  placegraph_msg_Keyframe wire{};
  WireBuffers buffers;
  ASSERT_TRUE(ToWire(keyframe, wire, buffers).ok());
  EXPECT_EQ(wire.landmark_ids._buffer, keyframe.landmark_ids.data());
  EXPECT_EQ(wire.landmark_ids._length, 50u);
  EXPECT_FALSE(wire.landmark_ids._release);  // Cyclone must never free it
}

TEST(CycloneConversions, EveryIdBoundIsCheckedByName) {
  core::Keyframe keyframe = messages::MakeKeyframe(1, 1);
  keyframe.map_id = std::string(65, 'm');
  placegraph_msg_Keyframe wire{};
  WireBuffers buffers;
  EXPECT_EQ(ToWire(keyframe, wire, buffers).message(),
            "Keyframe.map_id has 65 characters, the IDL allows at most 64");
  keyframe.map_id = std::string("a\0b", 3);
  EXPECT_EQ(ToWire(keyframe, wire, buffers).message(), "Keyframe.map_id contains a NUL character");
  keyframe.map_id = std::string(64, 'm');
  EXPECT_TRUE(ToWire(keyframe, wire, buffers).ok());
  core::Reject reject;
  reject.message = std::string(257, 'x');
  placegraph_msg_Reject wire_reject{};
  EXPECT_THAT(ToWire(reject, wire_reject, buffers).message(),
              HasSubstr("Reject.message has 257 characters, the IDL allows at most 256"));
}

TEST(CycloneConversions, SequenceBoundsAreCheckedByName) {
  WireBuffers buffers;
  core::DetectionSet set;
  set.detections.resize(1001);
  placegraph_msg_DetectionSet wire_set{};
  EXPECT_EQ(ToWire(set, wire_set, buffers).message(),
            "DetectionSet.detections has 1001 elements, the IDL allows at most 1000");
  core::Scan scan;
  scan.qualities.resize(4097);
  placegraph_msg_Scan wire_scan{};
  EXPECT_THAT(ToWire(scan, wire_scan, buffers).message(), HasSubstr("Scan.qualities has 4097"));
  core::PlaceInfo place;
  place.robots.assign(33, "r");
  core::MapQueryReply reply;
  reply.places.push_back(place);
  placegraph_msg_MapQueryReply wire_reply{};
  EXPECT_THAT(ToWire(reply, Correlation{"c", 1}, wire_reply, buffers).message(),
              HasSubstr("MapQueryReply.places[0]: PlaceInfo.robots has 33 elements"));
}

TEST(CycloneConversions, AnEnumOutsideTheIdlIsRefusedBothWays) {
  WireBuffers buffers;
  placegraph_msg_Reject wire{};
  wire.reason = static_cast<placegraph_msg_RejectReason>(99);
  core::Reject reject;
  EXPECT_THAT(FromWire(wire, reject).message(),
              HasSubstr("Reject.reason has value 99, outside the IDL enum (0..15)"));
  core::MapEvent event;
  event.kind = static_cast<core::EventKind>(4);
  placegraph_msg_MapEvent wire_event{};
  EXPECT_THAT(ToWire(event, wire_event, buffers).message(), HasSubstr("MapEvent.kind has value 4"));
}

TEST(CycloneConversions, AnUnterminatedStringIsReadToTheEndOfItsArrayOnly) {
  placegraph_msg_Ack wire{};
  std::memset(wire.robot_id, 'r', sizeof(wire.robot_id));  // no NUL anywhere
  core::Ack ack;
  ASSERT_TRUE(FromWire(wire, ack).ok());
  EXPECT_EQ(ack.robot_id, std::string(65, 'r'));
}

TEST(CycloneConversions, MapQueryReplyRoundTripsWithNestedSequences) {
  const core::MapQueryReply reply = messages::MakeMapQueryReply(3);
  placegraph_msg_MapQueryReply wire{};
  WireBuffers buffers;
  ASSERT_TRUE(ToWire(reply, Correlation{"client-7", 9}, wire, buffers).ok());
  EXPECT_EQ(CorrelationOf(wire.header).client_id, "client-7");
  EXPECT_EQ(CorrelationOf(wire.header).sequence_number, 9u);
  core::MapQueryReply back;
  ASSERT_TRUE(FromWire(wire, back).ok());
  messages::ExpectSameMapQueryReply(reply, back);
}

TEST(CycloneConversions, ReplyStatusIsCutToTheIdlBoundAndUnknownCodesBecomeInternal) {
  placegraph_msg_ReplyHeader header{};
  ToWire(NotFound(std::string(300, 'n')), Correlation{"c", 1}, header);
  const Status status = StatusFromWire(header);
  EXPECT_EQ(status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(status.message(), std::string(256, 'n'));
  header.error = static_cast<placegraph_msg_ErrorCode>(12);
  EXPECT_EQ(StatusFromWire(header).code(), ErrorCode::kInternal);
}

}  // namespace
}  // namespace placegraph::transport::cyclonedds
