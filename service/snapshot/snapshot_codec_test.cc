#include "service/snapshot/snapshot_codec.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/snapshot/snapshot_test_data.h"

namespace placegraph::snapshot {
namespace {

using ::testing::HasSubstr;

TEST(SnapshotCodec, RoundTripKeepsEveryField) {
  const MapSnapshot in = TestSnapshot();
  Result<MapSnapshot> out = DecodeSnapshot(EncodeSnapshot(in));
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out->map_id, "office");
  ASSERT_EQ(out->places.size(), 4u);
  const core::PlaceInfo& kitchen = out->places[0];
  EXPECT_EQ(kitchen.category, "kitchen");
  EXPECT_EQ(kitchen.keyframes, 2u);
  EXPECT_EQ(kitchen.min_x, 0.5);
  EXPECT_EQ(kitchen.max_y, 4.25);
  // The histogram by class id, whatever order it came in.
  EXPECT_EQ(kitchen.objects, (std::vector<core::ObjectCount>{{45, 1, 1}, {72, 2, 2}}));
  EXPECT_EQ(out->places[1].robots, (std::vector<std::string>{"r1", "r2"}));
  EXPECT_EQ(out->places[3].merged_into_id, 3u);
  ASSERT_EQ(out->place_edges.size(), 2u);
  EXPECT_EQ(out->place_edges[1].kind, core::EdgeKind::kStrong);
  EXPECT_TRUE(out->place_edges[1].blocked);
  ASSERT_EQ(out->keyframes.size(), 6u);
  EXPECT_EQ(out->keyframes[4].place_id, 3u);
  EXPECT_DOUBLE_EQ(out->keyframes[4].pose.yaw(), 0.3);
  EXPECT_EQ(out->junctions, in.junctions);
  EXPECT_EQ(out->corridor_edges, in.corridor_edges);
}

TEST(SnapshotCodec, OneMapGivesTheSameBytesInAnyOrder) {
  MapSnapshot shuffled = TestSnapshot();
  std::reverse(shuffled.places.begin(), shuffled.places.end());
  std::reverse(shuffled.keyframes.begin(), shuffled.keyframes.end());
  std::reverse(shuffled.junctions.begin(), shuffled.junctions.end());
  std::reverse(shuffled.place_edges.begin(), shuffled.place_edges.end());
  const std::string bytes = EncodeSnapshot(TestSnapshot());
  EXPECT_EQ(EncodeSnapshot(shuffled), bytes);
  Result<MapSnapshot> decoded = DecodeSnapshot(bytes);
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(EncodeSnapshot(*decoded), bytes);
}

TEST(SnapshotCodec, KeepsBlockedStateRestrictionsAndStatistics) {
  MapSnapshot in = TestSnapshot();
  in.blocked = {{2, "door locked", 42}};
  in.restrictions = {{"r2", 1, "stairs"}};
  in.traversal_statistics = {{1, 3, 4.5, 0.5, 4.0, 5.0}};
  in.edge_objects = {{core::kCorridorEdgeIdBase + 1, 1, 56, 1, 1.5, 0.5, -1, 3, 2}};
  Result<MapSnapshot> out = DecodeSnapshot(EncodeSnapshot(in));
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out->blocked, in.blocked);
  EXPECT_EQ(out->restrictions, in.restrictions);
  EXPECT_EQ(out->traversal_statistics, in.traversal_statistics);
  EXPECT_EQ(out->edge_objects, in.edge_objects);
}

TEST(SnapshotCodec, RefusesBytesThatAreNoSnapshot) {
  Result<MapSnapshot> out = DecodeSnapshot("\xff\xff\xff not protobuf");
  ASSERT_FALSE(out.ok());
  EXPECT_EQ(out.status().code(), ErrorCode::kInvalidArgument);
}

TEST(SnapshotCodec, RefusesAnEmptyFileAsAnUnknownVersion) {
  Result<MapSnapshot> out = DecodeSnapshot("");
  ASSERT_FALSE(out.ok());
  EXPECT_THAT(out.status().message(), HasSubstr("format version 0"));
}

TEST(SnapshotCodec, RefusesAnEdgeToAPlaceItLacks) {
  MapSnapshot in = TestSnapshot();
  in.place_edges[0].to = 99;
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("place edge 1 joins 1 and 99"));
}

TEST(SnapshotCodec, RefusesAPlaceListedTwice) {
  MapSnapshot in = TestSnapshot();
  in.places.push_back(in.places[0]);
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("place id 1 is 0 or listed twice"));
}

TEST(SnapshotCodec, RefusesAKeyframeInAPlaceItLacks) {
  MapSnapshot in = TestSnapshot();
  in.keyframes[0].place_id = 12;
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("keyframe 'r1'/1 names place 12"));
}

TEST(SnapshotCodec, RefusesAJunctionTypeOutOfRange) {
  MapSnapshot in = TestSnapshot();
  in.junctions[0].type = static_cast<core::JunctionType>(9);
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("junction 1: type 9"));
}

TEST(SnapshotCodec, RefusesAnEdgeStateListedTwice) {
  MapSnapshot in = TestSnapshot();
  in.blocked = {{2, "door locked", 42}, {2, "pallet", 43}};
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("edge 2 is blocked twice"));
  in.blocked = {};
  in.restrictions = {{"r2", 1, "stairs"}, {"r2", 1, "narrow"}};
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(),
              HasSubstr("edge 1 is restricted twice for robot 'r2'"));
  in.restrictions = {};
  in.traversal_statistics = {{1, 3, 4.5, 0.5, 4.0, 5.0}, {1, 1, 2.0, 0.0, 2.0, 2.0}};
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(),
              HasSubstr("edge 1 has its traversal statistics twice"));
}

TEST(SnapshotCodec, RefusesAnEdgeObjectOnAnEdgeItLacks) {
  MapSnapshot in = TestSnapshot();
  in.edge_objects = {{core::kCorridorEdgeIdBase + 9, 4, 56, 1, 1.5, 0.5, 1, 1, 0}};
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(),
              HasSubstr("edge object 4 stands on edge 281474976710665, not a corridor edge of the snapshot"));
}

TEST(SnapshotCodec, RefusesAnEdgeObjectThatIsNowhere) {
  MapSnapshot in = TestSnapshot();
  in.edge_objects = {{core::kCorridorEdgeIdBase + 1, 4, 56, 1, std::nan(""), 0.5, 1, 1, 0}};
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("edge object 4 has a d_n or d_e that is not finite"));
}

TEST(SnapshotCodec, RefusesACorridorEdgeToAJunctionItLacks) {
  MapSnapshot in = TestSnapshot();
  in.corridor_edges[1].to_id = 7;
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(),
              HasSubstr("corridor edge 281474976710658 joins 2 and 7"));
}

// The map's edge table holds both layers' edges: ids outside a layer's range would overwrite the
// other layer's edges.
TEST(SnapshotCodec, RefusesEdgeIdsOutsideTheirLayersRange) {
  MapSnapshot in = TestSnapshot();
  in.corridor_edges[0].edge_id = 1;
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("corridor edge id 1 is not"));
  in = TestSnapshot();
  in.place_edges[0].id = core::kCorridorEdgeIdBase + 9;
  EXPECT_THAT(DecodeSnapshot(EncodeSnapshot(in)).status().message(), HasSubstr("place edge id 281474976710665 is"));
}

}  // namespace
}  // namespace placegraph::snapshot
