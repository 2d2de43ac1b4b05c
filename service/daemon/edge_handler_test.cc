// The edge handler over a real SQLite store, wired to a route handler as the daemon wires them:
// blocked edges are avoided, announced, survive a restart and reopen when a robot drives them;
// restrictions hold for their robot only; learned traversal times steer --cost time.
#include "service/daemon/edge_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "client/process/child_process.h"
#include "service/core/junction_graph.h"
#include "service/daemon/edge_state_intake.h"
#include "service/daemon/route_handler.h"
#include "storage/sqlite/sqlite_map_store.h"

namespace placegraph::daemon {
namespace {

using ::testing::HasSubstr;

storage::StoredPlace MakePlace(uint64_t id, double x, double y) {
  core::Place p;
  p.id = id;
  p.centroid = Eigen::Vector2d(x, y);
  p.extent.extend(Eigen::Vector2d(x - 1, y - 1));
  p.extent.extend(Eigen::Vector2d(x + 1, y + 1));
  return storage::StoredPlace::Of(p);
}

core::PlaceEdge Edge(uint64_t id, uint64_t from, uint64_t to, double length, uint32_t traversals = 1) {
  return core::PlaceEdge{id, from, to, core::EdgeKind::kTraversed, length, traversals, false};
}

// Places 1 - 2 - 3 in a line (edges 1, 2: 10 m each) and 1 - 4 - 3 around (edges 3, 4: 15 m each).
class EdgeHandlerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Open();
    ASSERT_TRUE(store_->CreateMap("floor").ok());
    storage::PlaceGraphUpdate update;
    update.map_id = "floor";
    update.places = {MakePlace(1, 0, 0), MakePlace(2, 10, 0), MakePlace(3, 20, 0), MakePlace(4, 10, 10)};
    update.edges = {Edge(1, 1, 2, 10), Edge(2, 2, 3, 10), Edge(3, 1, 4, 15), Edge(4, 4, 3, 15)};
    Commit(std::move(update));
  }

  // Opens the store and the two handlers on it, as a daemon start does.
  void Open() {
    storage::MapStoreOptions options;
    options.path = dir_ + "/map.db";
    auto opened = storage::sqlite::SqliteMapStore::Open(options);
    ASSERT_TRUE(opened.ok()) << opened.status().ToString();
    store_ = std::move(*opened);
    routes_ = std::make_unique<RouteHandler>(store_.get());
    edges_ = std::make_unique<EdgeHandler>(
        store_.get(), [this](core::MapEvent e) { Publish(std::move(e)); },
        [this](const std::string& map_id) { routes_->OnEdgeNotesChanged(map_id); });
  }

  void Restart() {
    edges_.reset();
    routes_.reset();
    ASSERT_TRUE(store_->Close().ok());
    store_.reset();
    Open();
  }

  void Publish(core::MapEvent e) {
    routes_->OnMapEvent(e);
    events_.push_back(e);
    edges_->OnMapEvent(e);
  }

  void Commit(storage::PlaceGraphUpdate update) {
    ASSERT_TRUE(store_->EnqueuePlaceGraphUpdate(std::move(update)).ok());
    ASSERT_TRUE(store_->Flush().ok());
  }

  core::EdgeReply Run(core::EdgeCommand command, uint64_t edge, std::string robot = "", std::string reason = "") {
    return edges_->Handle({"floor", command, edge, std::move(robot), std::move(reason)});
  }

  std::vector<uint64_t> Route(uint64_t from, uint64_t to, std::string robot = "",
                              core::RouteCost cost = core::RouteCost::kLength) {
    core::RouteRequest r;
    r.map_id = "floor";
    r.from_id = from;
    r.to_id = to;
    r.robot_id = std::move(robot);
    r.cost = cost;
    core::RouteReply reply = routes_->Handle(r);
    EXPECT_TRUE(reply.status.ok()) << reply.status.ToString();
    std::vector<uint64_t> out;
    for (const core::RouteStep& s : reply.steps) out.push_back(s.node_id);
    return out;
  }

  void TearDown() override {
    edges_.reset();
    routes_.reset();
    if (store_) store_->Close();
    process::RemoveTree(dir_);
  }

  const std::string dir_ = process::MakeTempDir("placegraph-edge-handler");
  std::unique_ptr<storage::sqlite::SqliteMapStore> store_;
  std::unique_ptr<RouteHandler> routes_;
  std::unique_ptr<EdgeHandler> edges_;
  std::vector<core::MapEvent> events_;
};

const std::vector<uint64_t> kStraight = {1, 2, 3}, kAround = {1, 4, 3};

TEST_F(EdgeHandlerTest, ABlockedEdgeIsAvoidedAnnouncedAndListed) {
  EXPECT_EQ(Route(1, 3), kStraight);
  core::EdgeReply reply = Run(core::EdgeCommand::kBlock, 1, "", "pallet in the way");
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  ASSERT_EQ(reply.edges.size(), 1u);
  EXPECT_TRUE(reply.edges[0].blocked);
  EXPECT_EQ(Route(1, 3), kAround);
  ASSERT_EQ(events_.size(), 1u);
  EXPECT_EQ(events_[0].entity, core::EntityKind::kEdge);
  EXPECT_EQ(events_[0].entity_id, 1u);
  EXPECT_THAT(events_[0].detail, HasSubstr("blocked by cli: pallet in the way"));

  core::EdgeReply list = Run(core::EdgeCommand::kList, 0);
  ASSERT_TRUE(list.status.ok());
  ASSERT_EQ(list.edges.size(), 1u);
  EXPECT_EQ(list.edges[0].edge_id, 1u);
  EXPECT_TRUE(list.edges[0].blocked);
  EXPECT_EQ(list.edges[0].reason, "pallet in the way");
  EXPECT_EQ(list.edges[0].from_id, 1u);
  EXPECT_EQ(list.edges[0].to_id, 2u);

  ASSERT_TRUE(Run(core::EdgeCommand::kOpen, 1).status.ok());
  EXPECT_EQ(Route(1, 3), kStraight);
}

TEST_F(EdgeHandlerTest, UnknownEdgeOrMapIsNotFoundAndChangesNothing) {
  core::EdgeReply reply = Run(core::EdgeCommand::kBlock, 99);
  EXPECT_EQ(reply.status.code(), ErrorCode::kNotFound);
  EXPECT_THAT(reply.status.message(), HasSubstr("no edge 99"));
  reply = edges_->Handle({"cellar", core::EdgeCommand::kBlock, 1, "", ""});
  EXPECT_EQ(reply.status.code(), ErrorCode::kNotFound);
  EXPECT_THAT(reply.status.message(), HasSubstr("unknown map 'cellar'"));
  EXPECT_TRUE(events_.empty());
  EXPECT_TRUE(store_->ListEdgeStates("floor")->empty());
}

TEST_F(EdgeHandlerTest, ABlockSurvivesARestart) {
  ASSERT_TRUE(Run(core::EdgeCommand::kBlock, 2, "", "door locked").status.ok());
  Restart();
  EXPECT_EQ(Route(1, 3), kAround);
  core::EdgeReply list = Run(core::EdgeCommand::kList, 0);
  ASSERT_EQ(list.edges.size(), 1u);
  EXPECT_TRUE(list.edges[0].blocked);
}

TEST_F(EdgeHandlerTest, ARobotTraversingABlockedEdgeReopensIt) {
  ASSERT_TRUE(Run(core::EdgeCommand::kBlock, 1, "", "pallet").status.ok());
  Restart();  // the count at blocking comes from the store, not the handler's memory
  EXPECT_EQ(Route(1, 3), kAround);
  // The place layer counts one more traversal of edge 1 and announces it.
  storage::PlaceGraphUpdate update;
  update.map_id = "floor";
  update.edges = {Edge(1, 1, 2, 10, /*traversals=*/2)};
  Commit(std::move(update));
  core::MapEvent traversed;
  traversed.map_id = "floor";
  traversed.entity = core::EntityKind::kEdge;
  traversed.entity_id = 1;
  traversed.kind = core::EventKind::kUpdated;
  Publish(traversed);
  ASSERT_EQ(events_.size(), 3u);  // the block, the traversal, the reopening
  EXPECT_THAT(events_[2].detail, HasSubstr("edge 1 open: traversed by a robot"));
  EXPECT_EQ(Route(1, 3), kStraight);
  EXPECT_FALSE(store_->ListEdgeStates("floor")->at(0).blocked);
}

TEST_F(EdgeHandlerTest, AnEventWithoutANewTraversalLeavesTheBlock) {
  ASSERT_TRUE(Run(core::EdgeCommand::kBlock, 1, "", "pallet").status.ok());
  core::MapEvent updated;
  updated.map_id = "floor";
  updated.entity = core::EntityKind::kEdge;
  updated.entity_id = 1;
  updated.kind = core::EventKind::kUpdated;
  Publish(updated);
  EXPECT_EQ(Route(1, 3), kAround);
}

TEST_F(EdgeHandlerTest, ARestrictionHoldsForItsRobotOnly) {
  ASSERT_TRUE(Run(core::EdgeCommand::kRestrict, 2, "tall-bot", "low door").status.ok());
  EXPECT_EQ(Route(1, 3, "tall-bot"), kAround);
  EXPECT_EQ(Route(1, 3, "small-bot"), kStraight);
  EXPECT_EQ(Route(1, 3), kStraight);
  core::EdgeReply list = Run(core::EdgeCommand::kList, 0);
  ASSERT_EQ(list.restrictions.size(), 1u);
  EXPECT_EQ(list.restrictions[0], (core::EdgeRestrictionInfo{2, "tall-bot", "low door"}));
  Restart();
  EXPECT_EQ(Route(1, 3, "tall-bot"), kAround);
  ASSERT_TRUE(Run(core::EdgeCommand::kUnrestrict, 2, "tall-bot").status.ok());
  EXPECT_EQ(Route(1, 3, "tall-bot"), kStraight);
  EXPECT_EQ(Run(core::EdgeCommand::kUnrestrict, 2, "tall-bot").status.code(), ErrorCode::kNotFound);
}

TEST_F(EdgeHandlerTest, ARestrictionNeedsARobot) {
  core::EdgeReply reply = Run(core::EdgeCommand::kRestrict, 2);
  EXPECT_EQ(reply.status.code(), ErrorCode::kInvalidArgument);
  EXPECT_TRUE(store_->ListEdgeRestrictions("floor")->empty());
}

TEST_F(EdgeHandlerTest, LearnedTraversalTimesSteerTimeRoutesAndAreListed) {
  EXPECT_EQ(Route(1, 3, "", core::RouteCost::kTime), kStraight);
  // Edge 2 is slow in practice (a busy door): 10 minutes each time.
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(store_->AddEdgeTraversalTime("floor", 2, 600.0).ok());
  routes_->OnEdgeNotesChanged("floor");
  EXPECT_EQ(Route(1, 3, "", core::RouteCost::kTime), kAround);
  EXPECT_EQ(Route(1, 3, "", core::RouteCost::kLength), kStraight);
  core::EdgeReply list = Run(core::EdgeCommand::kList, 0);
  ASSERT_EQ(list.edges.size(), 1u);
  EXPECT_EQ(list.edges[0].timed_traversals, 3u);
  EXPECT_DOUBLE_EQ(list.edges[0].mean_s, 600.0);
}

TEST_F(EdgeHandlerTest, ARobotsReportBlocksAndOpensAsTheCliDoesAndARepeatChangesNothing) {
  std::vector<ingest::Rejection> refused;
  const auto take = [&](core::EdgeStateReport r) {
    TakeEdgeStateReport(r, {}, *edges_, [&](const core::EdgeStateReport&, ingest::Rejection why) { refused.push_back(why); });
  };
  take({"floor", "robot-a", 1, true, "door closed", 5});
  EXPECT_TRUE(refused.empty());
  EXPECT_EQ(Route(1, 3), kAround);
  ASSERT_EQ(events_.size(), 1u);
  EXPECT_THAT(events_[0].detail, HasSubstr("edge 1 blocked by robot-a: door closed"));
  core::EdgeReply list = Run(core::EdgeCommand::kList, 0);
  ASSERT_EQ(list.edges.size(), 1u);
  EXPECT_EQ(list.edges[0].changed_by, "robot-a");

  take({"floor", "robot-a", 1, true, "door closed", 5});  // replayed after a restart
  EXPECT_EQ(events_.size(), 1u) << "a repeat is not announced again";
  take({"floor", "robot-a", 1, false, "", 9});
  EXPECT_EQ(Route(1, 3), kStraight);
  ASSERT_EQ(events_.size(), 2u);
  EXPECT_THAT(events_[1].detail, HasSubstr("edge 1 open by robot-a"));
  EXPECT_TRUE(refused.empty());
}

TEST_F(EdgeHandlerTest, ARobotsBadReportIsRefusedByReasonAndChangesNothing) {
  std::vector<core::RejectReason> refused;
  const auto take = [&](core::EdgeStateReport r) {
    TakeEdgeStateReport(r, {}, *edges_, [&](const core::EdgeStateReport&, ingest::Rejection why) { refused.push_back(why.reason); });
  };
  take({"floor", "robot-a", 99, true, "", 1});
  take({"cellar", "robot-a", 1, true, "", 1});
  take({"floor", "robot-a", 1, true, "line\nbreak", 1});
  take({"floor", "robot-a", 1, true, std::string("nul\0inside", 10), 1});
  take({"floor", "", 1, true, "", 1});
  EXPECT_EQ(refused, (std::vector<core::RejectReason>{core::RejectReason::kUnknownEdge, core::RejectReason::kUnknownMap,
                                                      core::RejectReason::kBadValue, core::RejectReason::kBadValue,
                                                      core::RejectReason::kBadRobotId}));
  EXPECT_TRUE(events_.empty());
  EXPECT_EQ(Route(1, 3), kStraight);
}

TEST_F(EdgeHandlerTest, APriorCorridorIsBlockedOpenedAndAvoidedLikeAStoredEdge) {
  // A prior layer only (placegraph import-grid): T 0 - L 1 - T 2 straight (10 m each), 0 - L 3 - 2 around.
  ASSERT_TRUE(store_->CreateMap("prior").ok());
  storage::PriorLayer prior;
  prior.source = "test grid";
  prior.junctions = {{core::JunctionType::kT, 0, 0}, {core::JunctionType::kL, 10, 0}, {core::JunctionType::kT, 20, 0},
                     {core::JunctionType::kL, 10, 10}};
  prior.corridors = {{0, 1, 10, 2}, {1, 2, 10, 2}, {0, 3, 15, 2}, {2, 3, 15, 2}};
  ASSERT_TRUE(store_->ReplacePriorLayer("prior", prior).ok());
  const auto id = [](uint64_t index) { return core::kPriorIdBase + 1 + index; };
  const auto route = [&] {
    core::RouteRequest r;
    r.map_id = "prior";
    r.from_kind = r.to_kind = core::NodeKind::kJunction;
    r.from_id = id(0);
    r.to_id = id(2);
    const core::RouteReply reply = routes_->Handle(r);
    EXPECT_TRUE(reply.status.ok()) << reply.status.ToString();
    std::vector<uint64_t> nodes;
    for (const core::RouteStep& step : reply.steps) nodes.push_back(step.node_id);
    return nodes;
  };
  const std::vector<uint64_t> straight = {id(0), id(1), id(2)}, around = {id(0), id(3), id(2)};
  EXPECT_EQ(route(), straight);
  core::EdgeReply blocked = edges_->Handle({"prior", core::EdgeCommand::kBlock, id(1), "", "flooded"});
  ASSERT_TRUE(blocked.status.ok()) << blocked.status.ToString();
  ASSERT_EQ(blocked.edges.size(), 1u);
  EXPECT_EQ(blocked.edges[0].from_kind, core::NodeKind::kJunction);
  EXPECT_EQ(blocked.edges[0].to_id, id(2));
  EXPECT_DOUBLE_EQ(blocked.edges[0].length_m, 10.0);
  EXPECT_EQ(route(), around);
  core::EdgeReply list = edges_->Handle({"prior", core::EdgeCommand::kList, 0, "", ""});
  ASSERT_EQ(list.edges.size(), 1u);
  EXPECT_TRUE(list.edges[0].blocked);
  ASSERT_TRUE(edges_->Handle({"prior", core::EdgeCommand::kOpen, id(1), "", ""}).status.ok());
  EXPECT_EQ(route(), straight) << "opened again, and still in the route graph";
  EXPECT_EQ(edges_->Handle({"prior", core::EdgeCommand::kBlock, id(9), "", ""}).status.code(), ErrorCode::kNotFound)
      << "a prior id with no corridor";
}

}  // namespace
}  // namespace placegraph::daemon
