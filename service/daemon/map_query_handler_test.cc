// The map query handler over a real SQLite store: a place with more neighbours and robots than one
// reply lists (a hospital corridor with 70 rooms off it) is listed, not a failed page.
#include "service/daemon/map_query_handler.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "client/process/child_process.h"
#include "service/ingest/ingest_pipeline.h"
#include "service/transport/wire_bounds.h"
#include "storage/sqlite/sqlite_map_store.h"
#include "tests/testing/keyframe_factory.h"

namespace placegraph::daemon {
namespace {

using testing::MakeKeyframe;

constexpr int kRooms = 70;   // more than the IDL's 64 neighbours
constexpr int kRobots = 40;  // more than its 32 robots

storage::StoredPlace MakePlace(uint64_t id, double x) {
  core::Place p;
  p.id = id;
  p.centroid = Eigen::Vector2d(x, 1.0);
  p.extent.extend(Eigen::Vector2d(x - 1, 0));
  p.extent.extend(Eigen::Vector2d(x + 1, 2));
  return storage::StoredPlace::Of(p);
}

class MapQueryHandlerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    storage::MapStoreOptions options;
    options.path = dir_ + "/map.db";
    auto opened = storage::sqlite::SqliteMapStore::Open(options);
    ASSERT_TRUE(opened.ok()) << opened.status().ToString();
    store_ = std::move(*opened);
    ASSERT_TRUE(store_->CreateMap("ward").ok());
    // Place 1, the corridor: one keyframe of each robot, and an edge to each of the rooms 2..71.
    storage::PlaceGraphUpdate update;
    update.map_id = "ward";
    update.places.push_back(MakePlace(1, 0.0));
    for (int r = 0; r < kRobots; ++r) {
      const std::string robot = "robot-" + std::to_string(r);
      ASSERT_TRUE(store_->EnqueueKeyframe(MakeKeyframe("ward", robot, 1, 4)).ok());
      update.keyframe_places.push_back({{robot, 1}, 1});
    }
    for (uint64_t room = 2; room < 2 + kRooms; ++room) {
      update.places.push_back(MakePlace(room, 3.0 * room));
      update.edges.push_back(core::PlaceEdge{room, 1, room, core::EdgeKind::kTraversed, 3.0, 1, false});
    }
    ASSERT_TRUE(store_->EnqueuePlaceGraphUpdate(update).ok());
    ASSERT_TRUE(store_->Flush().ok());
    handler_ = std::make_unique<MapQueryHandler>(store_.get(), nullptr, [](core::MapEvent) {}, 10, 100);
  }

  core::MapQueryReply Query(core::MapQueryKind kind, uint64_t entity_id) {
    core::MapQueryRequest request;
    request.kind = kind;
    request.map_id = "ward";
    request.entity_id = entity_id;
    return handler_->Handle(request);
  }

  void TearDown() override {
    handler_.reset();
    if (store_) {
      EXPECT_TRUE(store_->Close().ok());
    }
    process::RemoveTree(dir_);
  }

  const std::string dir_ = process::MakeTempDir("placegraph-map-query-handler");
  std::unique_ptr<storage::sqlite::SqliteMapStore> store_;
  std::unique_ptr<MapQueryHandler> handler_;
};

TEST_F(MapQueryHandlerTest, AHubListsTheFirstNeighboursAndRobotsAndCountsThemAll) {
  for (core::MapQueryKind kind : {core::MapQueryKind::kListPlaces, core::MapQueryKind::kGetPlace}) {
    const core::MapQueryReply reply = Query(kind, kind == core::MapQueryKind::kGetPlace ? 1 : 0);
    ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
    ASSERT_FALSE(reply.places.empty());
    const core::PlaceInfo& hub = reply.places.front();
    EXPECT_EQ(hub.place_id, 1u);
    EXPECT_EQ(hub.neighbour_count, static_cast<uint32_t>(kRooms));
    EXPECT_EQ(hub.robot_count, static_cast<uint32_t>(kRobots));
    ASSERT_EQ(hub.neighbours.size(), transport::idl::kMaxPlaceNeighbours);
    EXPECT_EQ(hub.robots.size(), transport::idl::kMaxPlaceRobots);
    for (size_t i = 0; i < hub.neighbours.size(); ++i) EXPECT_EQ(hub.neighbours[i], i + 2) << "in edge order";
  }
}

TEST_F(MapQueryHandlerTest, EveryRoomOffTheHubIsListedWithItsOneNeighbour) {
  const core::MapQueryReply reply = Query(core::MapQueryKind::kListPlaces, 0);
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  ASSERT_EQ(reply.places.size(), static_cast<size_t>(1 + kRooms));
  for (size_t i = 1; i < reply.places.size(); ++i) {
    EXPECT_EQ(reply.places[i].neighbours, std::vector<uint64_t>{1});
    EXPECT_EQ(reply.places[i].neighbour_count, 1u);
    EXPECT_EQ(reply.places[i].robot_count, 0u);
  }
}

TEST_F(MapQueryHandlerTest, AStatusOfMoreRobotsThanAReplyListsKeepsTheMostRecentAndCountsAll) {
  int64_t now = 0;
  ingest::IngestPipeline pipeline({}, store_.get(), [](const core::Reject&) {}, [](const core::Ack&) {},
                                  [&now] { return now += 1000; });
  ASSERT_TRUE(pipeline.Start().ok());
  MapQueryHandler handler(store_.get(), &pipeline, [](core::MapEvent) {}, 10, 100);
  // A misconfigured fleet: 1,100 robot ids for a map that does not exist, each refused.
  const int sent = 1100;
  for (int r = 0; r < sent; ++r) pipeline.OnKeyframe(MakeKeyframe("no-such-map", "robot-" + std::to_string(r), 1, 4));
  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kStatus;
  const core::MapQueryReply reply = handler.Handle(request);
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  EXPECT_EQ(reply.robot_count, static_cast<uint32_t>(sent + kRobots)) << "and the 40 of the stored map";
  ASSERT_EQ(reply.robots.size(), transport::idl::kMaxRobots);
  EXPECT_EQ(reply.rejects_total, static_cast<uint64_t>(sent));
  int64_t oldest_listed = INT64_MAX;
  for (const core::RobotStatus& r : reply.robots) oldest_listed = std::min(oldest_listed, r.last_seen_ns);
  int listed_before = 0;  // robots seen no later than the oldest listed one
  for (const core::RobotStatus& r : reply.robots) listed_before += r.last_seen_ns <= oldest_listed;
  EXPECT_EQ(listed_before, 1) << "the listed robots are the most recently seen ones";
  for (size_t i = 1; i < reply.robots.size(); ++i) {
    EXPECT_LT(reply.robots[i - 1].robot_id, reply.robots[i].robot_id) << "still in the order of their ids";
  }
  pipeline.StopIntake();
}

}  // namespace
}  // namespace placegraph::daemon
