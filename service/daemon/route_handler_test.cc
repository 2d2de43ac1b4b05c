// The route handler over a real SQLite store: routes by id, pose, category and class, its errors,
// and a map that grows after the first route (applied from its events, not re-read whole).
#include "service/daemon/route_handler.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "service/core/junction_graph.h"
#include "service/daemon/stored_map_fixture.h"

namespace placegraph::daemon {
namespace {

using core::NodeKind;
using core::RouteError;
using ::testing::HasSubstr;

storage::StoredPlace MakePlace(uint64_t id, double x, const std::string& category, int object_class = -1) {
  core::Place p;
  p.id = id;
  p.centroid = Eigen::Vector2d(x, 0.0);
  p.extent.extend(Eigen::Vector2d(x - 2, -2));
  p.extent.extend(Eigen::Vector2d(x + 2, 2));
  p.category = category;
  if (object_class >= 0) p.object_counts[object_class] = 1, p.object_sightings[object_class] = 1;
  return storage::StoredPlace::Of(p);
}

core::MapEvent Event(core::EntityKind entity, uint64_t id) {
  core::MapEvent e;
  e.map_id = "floor";
  e.entity = entity;
  e.entity_id = id;
  return e;
}

// The kitchen (place 2, a refrigerator seen) at x = -10, the corridor (place 1) at 0 with T
// junction 5 in it, the office (place 3) at x = 10; place edges 1-2 and 1-3.
class RouteHandlerTest : public StoredMapTest {
 protected:
  void SetUp() override {
    StoredMapTest::SetUp();
    storage::PlaceGraphUpdate update;
    update.map_id = "floor";
    update.places = {MakePlace(1, 0, "corridor"), MakePlace(2, -10, "kitchen", 72), MakePlace(3, 10, "office")};
    update.edges.push_back(core::PlaceEdge{1, 1, 2, core::EdgeKind::kTraversed, 10.0, 1, false});
    update.edges.push_back(core::PlaceEdge{2, 1, 3, core::EdgeKind::kTraversed, 10.0, 1, false});
    update.junctions.junctions.push_back({5, core::JunctionType::kT, 0.5, 0.0, 3, 1});
    Commit(std::move(update));
    handler_ = std::make_unique<RouteHandler>(store_.get());
  }

  core::RouteRequest Request(uint64_t from, uint64_t to) {
    core::RouteRequest r;
    r.map_id = "floor";
    r.from_id = from;
    r.to_id = to;
    return r;
  }

  static std::vector<uint64_t> Nodes(const core::RouteReply& reply) {
    std::vector<uint64_t> out;
    for (const core::RouteStep& s : reply.steps) out.push_back(s.node_id);
    return out;
  }

  void TearDown() override {
    handler_.reset();
    StoredMapTest::TearDown();
  }

  std::unique_ptr<RouteHandler> handler_;
};

TEST_F(RouteHandlerTest, RoutesBetweenPlacesWithDirections) {
  core::RouteReply reply = handler_->Handle(Request(2, 3));
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  EXPECT_EQ(Nodes(reply), (std::vector<uint64_t>{2, 1, 3}));
  EXPECT_DOUBLE_EQ(reply.length_m, 20.0);
  EXPECT_EQ(reply.steps.front().instruction, "start at the kitchen (place 2)");
  EXPECT_EQ(reply.steps.back().instruction, "10.0 m to the office (place 3)");
}

TEST_F(RouteHandlerTest, RoutesFromAPoseToACategoryAndAClass) {
  core::RouteRequest r = Request(0, 0);
  r.from_by = core::RouteEndKind::kPose;
  r.from_x = 9.0;  // in the office
  r.to_by = core::RouteEndKind::kCategory;
  r.to_category = "kitchen";
  core::RouteReply reply = handler_->Handle(r);
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  EXPECT_EQ(Nodes(reply), (std::vector<uint64_t>{3, 1, 2}));
  r.to_by = core::RouteEndKind::kObjectClass;
  r.to_class = 72;  // refrigerator
  EXPECT_EQ(Nodes(handler_->Handle(r)), (std::vector<uint64_t>{3, 1, 2}));
}

TEST_F(RouteHandlerTest, FromTheJunctionThroughItsPlace) {
  core::RouteRequest r = Request(5, 3);
  r.from_kind = NodeKind::kJunction;
  core::RouteReply reply = handler_->Handle(r);
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  EXPECT_EQ(Nodes(reply), (std::vector<uint64_t>{5, 1, 3}));
  EXPECT_EQ(reply.steps[0].instruction, "start at T junction 5");
  EXPECT_EQ(reply.steps[1].edge_id, core::kMembershipEdgeIdBase + 5);
}

TEST_F(RouteHandlerTest, ErrorsSayWhatIsWrong) {
  core::RouteRequest r = Request(2, 99);
  core::RouteReply reply = handler_->Handle(r);
  EXPECT_EQ(reply.error, RouteError::kUnknownNode);
  EXPECT_EQ(reply.status.message(), "to: unknown node place:99");
  r.map_id = "cellar";
  EXPECT_EQ(handler_->Handle(r).error, RouteError::kUnknownMap);
  r = Request(2, 3);
  r.to_by = core::RouteEndKind::kCategory;
  r.to_category = "bathroom";
  EXPECT_EQ(handler_->Handle(r).error, RouteError::kUnknownCategory);
  r = Request(2, 3);
  r.from_by = core::RouteEndKind::kPose;
  r.from_x = 500;
  reply = handler_->Handle(r);
  EXPECT_EQ(reply.error, RouteError::kBadPose);
  EXPECT_EQ(reply.status.code(), ErrorCode::kInvalidArgument);
  r = Request(2, 3);
  r.avoid_nodes = {{NodeKind::kPlace, 1}};
  reply = handler_->Handle(r);
  EXPECT_EQ(reply.error, RouteError::kNoRoute);
  EXPECT_EQ(reply.status.message(), "no route from place:2 to place:3");
}

TEST_F(RouteHandlerTest, LocalizableCostIsRefusedNotFallenBackFrom) {
  core::RouteRequest r = Request(2, 3);
  r.cost = core::RouteCost::kLocalizable;
  core::RouteReply reply = handler_->Handle(r);
  EXPECT_EQ(reply.error, RouteError::kCostUnavailable);
  EXPECT_EQ(reply.status.code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(reply.status.message(), HasSubstr("localizable cost needs the localization layer"));
  EXPECT_TRUE(reply.steps.empty());
}

TEST_F(RouteHandlerTest, TimeCostIsLengthAtTheNominalSpeed) {
  core::RouteRequest r = Request(2, 3);
  r.cost = core::RouteCost::kTime;
  core::RouteReply reply = handler_->Handle(r);
  ASSERT_TRUE(reply.status.ok());
  EXPECT_DOUBLE_EQ(reply.cost, 20.0 / mapping::routing::RouteOptions{}.nominal_speed_mps);
}

TEST_F(RouteHandlerTest, MapChangesAfterTheFirstRouteArriveByTheirEvents) {
  ASSERT_TRUE(handler_->Handle(Request(2, 3)).status.ok());  // loads the map
  // A lab (place 4) beyond the office, then the corridor-office edge gone.
  storage::PlaceGraphUpdate update;
  update.map_id = "floor";
  update.places = {MakePlace(4, 20, "lab")};
  update.edges.push_back(core::PlaceEdge{3, 3, 4, core::EdgeKind::kTraversed, 10.0, 1, false});
  Commit(std::move(update));
  EXPECT_EQ(handler_->Handle(Request(2, 4)).error, RouteError::kUnknownNode);  // not announced yet
  handler_->OnMapEvent(Event(core::EntityKind::kPlace, 4));
  handler_->OnMapEvent(Event(core::EntityKind::kEdge, 3));
  EXPECT_EQ(Nodes(handler_->Handle(Request(2, 4))), (std::vector<uint64_t>{2, 1, 3, 4}));

  storage::PlaceGraphUpdate removal;
  removal.map_id = "floor";
  removal.removed_edges = {2};
  Commit(std::move(removal));
  handler_->OnMapEvent(Event(core::EntityKind::kEdge, 2));
  EXPECT_EQ(handler_->Handle(Request(2, 4)).error, RouteError::kNoRoute);
}

TEST_F(RouteHandlerTest, AJunctionThatMovedToAnotherPlaceIsReadAgain) {
  core::RouteRequest r = Request(5, 3);
  r.from_kind = NodeKind::kJunction;
  EXPECT_EQ(Nodes(handler_->Handle(r)), (std::vector<uint64_t>{5, 1, 3}));
  storage::PlaceGraphUpdate update;
  update.map_id = "floor";
  update.junctions.junctions.push_back({5, core::JunctionType::kL, 9.5, 0.0, 4, 3});  // now in the office
  Commit(std::move(update));
  handler_->OnMapEvent(Event(core::EntityKind::kJunction, 5));
  core::RouteReply reply = handler_->Handle(r);
  EXPECT_EQ(Nodes(reply), (std::vector<uint64_t>{5, 3}));
  EXPECT_EQ(reply.steps[0].instruction, "start at L junction 5");
}

}  // namespace
}  // namespace placegraph::daemon
