// The write-side bound checks and the read-side enum checks derived from VisitWireFields, without
// DDS: every bound refused by name, the element prefixes, and the reply status helpers.
#include "service/transport/wire_bounds.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace placegraph::transport {
namespace {

using ::testing::HasSubstr;

TEST(CheckWireBounds, AnIdOverSixtyFourCharactersIsRefusedNamingFieldAndBound) {
  core::Keyframe keyframe;
  keyframe.robot_id = std::string(65, 'r');
  EXPECT_EQ(CheckWireBounds(keyframe).code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(CheckWireBounds(keyframe).message(),
            "Keyframe.robot_id has 65 characters, the IDL allows at most 64");
  keyframe.robot_id = std::string(64, 'r');
  EXPECT_TRUE(CheckWireBounds(keyframe).ok());
}

TEST(CheckWireBounds, TheFirstBrokenFieldInIdlOrderIsNamed) {
  core::Keyframe keyframe;
  keyframe.map_id = std::string(65, 'm');
  keyframe.landmark_ids.assign(100001, 5);
  EXPECT_THAT(CheckWireBounds(keyframe).message(), HasSubstr("Keyframe.map_id"));
  keyframe.map_id = "floor-3";
  EXPECT_EQ(CheckWireBounds(keyframe).message(),
            "Keyframe.landmark_ids has 100001 elements, the IDL allows at most 100000");
}

TEST(CheckWireBounds, AnIdWithANulCharacterIsRefused) {
  core::Keyframe keyframe;
  keyframe.map_id = std::string("a\0b", 3);
  EXPECT_EQ(CheckWireBounds(keyframe).message(), "Keyframe.map_id contains a NUL character");
}

TEST(CheckWireBounds, TextsAndSequencesOfEveryTopicAreCheckedByName) {
  core::Reject reject;
  reject.message = std::string(257, 'x');
  EXPECT_EQ(CheckWireBounds(reject).message(),
            "Reject.message has 257 characters, the IDL allows at most 256");
  core::DetectionSet set;
  set.detections.resize(1001);
  EXPECT_EQ(CheckWireBounds(set).message(),
            "DetectionSet.detections has 1001 elements, the IDL allows at most 1000");
  core::Scan scan;
  scan.qualities.resize(4097);
  EXPECT_THAT(CheckWireBounds(scan).message(), HasSubstr("Scan.qualities has 4097"));
  core::LoopClosure closure;
  closure.matched_robot_id = std::string(65, 'b');
  EXPECT_THAT(CheckWireBounds(closure).message(), HasSubstr("LoopClosure.matched_robot_id"));
  core::Ack ack;
  ack.map_id = std::string(65, 'm');
  EXPECT_THAT(CheckWireBounds(ack).message(), HasSubstr("Ack.map_id has 65 characters"));
  core::MapEvent event;
  event.detail = std::string(300, 'd');
  EXPECT_THAT(CheckWireBounds(event).message(), HasSubstr("MapEvent.detail has 300 characters"));
}

TEST(CheckWireBounds, AnEnumOutsideTheIdlIsRefusedBeforeAWrite) {
  core::MapEvent event;
  event.kind = static_cast<core::EventKind>(4);
  EXPECT_EQ(CheckWireBounds(event).message(),
            "MapEvent.kind has value 4, outside the IDL enum (0..3)");
  core::RouteRequest request;
  request.to_kind = static_cast<core::NodeKind>(2);
  EXPECT_THAT(CheckWireBounds(request).message(), HasSubstr("RouteRequest.to_kind has value 2"));
}

TEST(CheckWireBounds, AConfigEntryOverItsBoundsIsRefusedNamingIt) {
  core::ConfigReply reply;
  reply.entries = {{"db", "/var/lib/placegraph/map.db", "SQLite map database"},
                   {std::string(128, 'k'), std::string(1024, 'v'), std::string(256, 'c')}};
  EXPECT_TRUE(CheckWireBounds(reply).ok()) << CheckWireBounds(reply).ToString();
  reply.entries[1].value.push_back('v');
  EXPECT_EQ(CheckWireBounds(reply).message(),
            "ConfigReply.entries[1]: ConfigEntry.value has 1025 characters, the IDL allows at most "
            "1024");
  reply.entries.resize(1025);
  EXPECT_THAT(CheckWireBounds(reply).message(), HasSubstr("ConfigReply.entries has 1025 elements"));
}

TEST(CheckWireBounds, AJunctionReplyOverItsBoundsIsRefusedNamingIt) {
  core::JunctionsReply reply;
  reply.junctions.resize(4096);
  reply.edges.resize(8192);
  EXPECT_TRUE(CheckWireBounds(reply).ok()) << CheckWireBounds(reply).ToString();
  reply.junctions[3].type = static_cast<core::JunctionType>(5);
  EXPECT_THAT(CheckWireBounds(reply).message(), HasSubstr("JunctionsReply.junctions[3]: JunctionInfo.type has value 5"));
  reply.junctions[3].type = core::JunctionType::kEnd;
  reply.edges.resize(8193);
  EXPECT_THAT(CheckWireBounds(reply).message(), HasSubstr("JunctionsReply.edges has 8193 elements"));
}

TEST(CheckWireBounds, APriorOverItsBoundsIsRefusedNamingIt) {
  core::ImportPriorRequest request;
  request.map_id = "lab";
  request.junctions.resize(4096, {core::JunctionType::kT, 0.0, 0.0});
  EXPECT_TRUE(CheckWireBounds(request).ok()) << CheckWireBounds(request).ToString();
  request.junctions[7].type = static_cast<core::JunctionType>(9);
  EXPECT_THAT(CheckWireBounds(request).message(), HasSubstr("ImportPriorRequest.junctions[7]: PriorJunction.type has value 9"));
  request.junctions[7].type = core::JunctionType::kL;
  request.source.assign(257, 'x');
  EXPECT_THAT(CheckWireBounds(request).message(), HasSubstr("ImportPriorRequest.source has 257 characters"));
  request.source.clear();
  request.corridors.resize(8193);
  EXPECT_THAT(CheckWireBounds(request).message(), HasSubstr("ImportPriorRequest.corridors has 8193 elements"));
}

TEST(CheckWireBounds, NestedElementsArePrefixedWithTheirPosition) {
  core::MapQueryReply reply;
  reply.places.resize(2);
  reply.places[1].robots.assign(5, "robot");
  reply.places[1].robots[4] = std::string(70, 'r');
  EXPECT_EQ(CheckWireBounds(reply).message(),
            "MapQueryReply.places[1]: PlaceInfo.robots[4]: robot id has 70 characters, the IDL "
            "allows at most 64");
  reply.places[1].robots.assign(33, "r");
  EXPECT_THAT(CheckWireBounds(reply).message(),
              HasSubstr("MapQueryReply.places[1]: PlaceInfo.robots has 33 elements"));
  core::RouteReply route;
  route.steps.push_back({core::NodeKind::kPlace, 1, 0, 0, 0, std::string(129, 'i')});
  EXPECT_THAT(CheckWireBounds(route).message(),
              HasSubstr("RouteReply.steps[0]: RouteStep.instruction has 129 characters"));
  core::LocalizeRequest localize;
  localize.steps.resize(2);
  localize.steps[1].objects.resize(65);
  EXPECT_THAT(CheckWireBounds(localize).message(),
              HasSubstr("LocalizeRequest.steps[1]: ObservedStep.objects has 65 elements"));
  core::LocalizeReply hypotheses;
  hypotheses.hypotheses.resize(1);
  hypotheses.hypotheses[0].junction_ids.resize(65);
  EXPECT_THAT(CheckWireBounds(hypotheses).message(),
              HasSubstr("LocalizeReply.hypotheses[0]: PathHypothesis.junction_ids has 65"));
  core::MapQueryReply counts;
  counts.reject_counts.push_back({"robot-a", static_cast<core::RejectReason>(core::kRejectReasonCount), 1});
  EXPECT_THAT(CheckWireBounds(counts).message(),
              HasSubstr("MapQueryReply.reject_counts[0]: RejectCount.reason has value " +
                        std::to_string(core::kRejectReasonCount)));
}

TEST(CheckWireBounds, CategoryVectorsAndMapCategoriesAreBounded) {
  core::CategoryVector vector{"floor-3", "robot-a", 7, 0, std::vector<float>(64, 1.f / 64)};
  EXPECT_TRUE(CheckWireBounds(vector).ok());
  vector.probabilities.push_back(0.f);
  EXPECT_EQ(CheckWireBounds(vector).message(),
            "CategoryVector.probabilities has 65 elements, the IDL allows at most 64");
  core::MapQueryRequest create;
  create.categories = {"office", std::string(65, 'c')};
  EXPECT_THAT(CheckWireBounds(create).message(), HasSubstr("MapQueryRequest.categories[1]: category has 65"));
  create.categories = {"office"};
  create.category_prior.assign(65, 1.0);
  EXPECT_THAT(CheckWireBounds(create).message(), HasSubstr("MapQueryRequest.category_prior has 65"));
}

TEST(CheckWireBounds, RequestsAndTheirHeaderAreChecked) {
  core::LocalizeRequest request;
  request.steps.resize(65);
  EXPECT_EQ(CheckWireBounds(request).message(),
            "LocalizeRequest.steps has 65 elements, the IDL allows at most 64");
  core::MapQueryRequest query;
  query.map_id = std::string(65, 'm');
  EXPECT_THAT(CheckWireBounds(query).message(), HasSubstr("MapQueryRequest.map_id"));
  EXPECT_EQ(CheckWireBounds(Correlation{std::string(65, 'c'), 1}).message(),
            "RequestHeader.client_id has 65 characters, the IDL allows at most 64");
  core::LocalizeReply reply;
  reply.hypotheses.resize(33);
  EXPECT_EQ(CheckWireBounds(reply).message(),
            "LocalizeReply.hypotheses has 33 elements, the IDL allows at most 32");
}

TEST(CheckWireEnums, OnlyEnumsAreCheckedOnTheReadSide) {
  core::Keyframe keyframe;
  keyframe.landmark_ids.assign(150000, 7);  // Fast DDS reads it; the daemon rejects it later
  keyframe.map_id = std::string(100, 'm');
  EXPECT_TRUE(CheckWireEnums(keyframe).ok());
  keyframe.tracking = EnumFromWire<core::TrackingState>(7);
  EXPECT_EQ(CheckWireEnums(keyframe).message(),
            "Keyframe.tracking has value 7, outside the IDL enum (0..2)");
  core::Reject reject;
  reject.reason = EnumFromWire<core::RejectReason>(99);
  EXPECT_THAT(CheckWireEnums(reject).message(),
              HasSubstr("Reject.reason has value 99, outside the IDL enum (0.." +
                        std::to_string(core::kRejectReasonCount - 1) + ")"));
  core::LocalizeRequest request;
  request.steps.resize(3);
  request.steps[2].junction = EnumFromWire<core::JunctionType>(5);
  EXPECT_THAT(CheckWireEnums(request).message(),
              HasSubstr("LocalizeRequest.steps[2]: ObservedStep.junction has value 5"));
  request.steps[2].junction = core::JunctionType::kT;
  request.first_junction = EnumFromWire<core::JunctionType>(9);
  EXPECT_EQ(CheckWireEnums(request).message(),
            "LocalizeRequest.first_junction has value 9, outside the IDL enum (0..4)");
  core::LocalizeReply reply;
  reply.error = EnumFromWire<core::LocalizeError>(core::kLocalizeErrorCount);
  EXPECT_EQ(CheckWireEnums(reply).message(), "LocalizeReply.error has value 7, outside the IDL enum (0..6)");
}

TEST(EnumFromWire, AValueBeyondTheCoreRangeStaysOutOfRange) {
  // 257 would wrap to 1 (a valid kind) in the core enum's uint8_t.
  core::MapEvent event;
  event.kind = EnumFromWire<core::EventKind>(257);
  EXPECT_FALSE(CheckWireEnums(event).ok());
}

TEST(ReplyMessageOf, ALongMessageIsCutToTheIdlBoundAndAtANul) {
  EXPECT_EQ(ReplyMessageOf(Internal(std::string(300, 'e'))), std::string(256, 'e'));
  EXPECT_EQ(ReplyMessageOf(Internal(std::string("ab\0cd", 5))), "ab");
}

TEST(ReplyStatusOf, AnUnknownErrorCodeBecomesInternalNamingIt) {
  const Status status = ReplyStatusOf(40, "from the future");
  EXPECT_EQ(status.code(), ErrorCode::kInternal);
  EXPECT_THAT(status.message(), HasSubstr("unknown error code 40"));
  EXPECT_EQ(ReplyStatusOf(5, "gone").code(), static_cast<ErrorCode>(5));
  EXPECT_TRUE(ReplyStatusOf(0, "").ok());
}

}  // namespace
}  // namespace placegraph::transport
