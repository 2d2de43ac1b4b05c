// The localize handler over a real SQLite store: a travelled path found top-1, each LocalizeError,
// and the LocalizationMap kept between queries, rebuilt only after the layer's events.
#include "service/daemon/localize_handler.h"

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "service/core/junction_graph.h"
#include "service/daemon/stored_map_fixture.h"

namespace placegraph::daemon {
namespace {

using core::JunctionType;
using core::LocalizeError;
using ::testing::HasSubstr;

constexpr uint64_t kEdge = core::kCorridorEdgeIdBase;

core::CorridorEdgeInfo Edge(uint64_t id, uint64_t from, uint64_t to, double length_m) {
  core::CorridorEdgeInfo e;
  e.edge_id = kEdge + id;
  e.from_id = from;
  e.to_id = to;
  e.length_m = length_m;
  e.traversals = 2;
  return e;
}

// END 1 (0, 0) -- 10 m -- T 2 (10, 0) -- 15 m -- END 4 (25, 0); L 3 at (10, 8) off T 2, 8 m north.
class LocalizeHandlerTest : public StoredMapTest {
 protected:
  void SetUp() override {
    StoredMapTest::SetUp();
    ASSERT_TRUE(store_->CreateMap("empty").ok());
    storage::PlaceGraphUpdate update;
    update.map_id = "floor";
    update.junctions.junctions = {{1, JunctionType::kEnd, 0, 0, 3, 0},
                                  {2, JunctionType::kT, 10, 0, 3, 0},
                                  {3, JunctionType::kL, 10, 8, 3, 0},
                                  {4, JunctionType::kEnd, 25, 0, 3, 0}};
    update.junctions.edges = {Edge(1, 1, 2, 10), Edge(2, 2, 3, 8), Edge(3, 2, 4, 15)};
    Commit(std::move(update));
    handler_ = std::make_unique<LocalizeHandler>(store_.get());
  }

  void TearDown() override {
    handler_.reset();
    StoredMapTest::TearDown();
  }

  // From END 1 (detected) east to T 2, left (north) to L 3.
  static core::LocalizeRequest EndTeeEll() {
    core::LocalizeRequest r;
    r.map_id = "floor";
    r.first_node_detected = true;
    r.first_junction = JunctionType::kEnd;
    r.steps.push_back({JunctionType::kT, static_cast<float>(std::numbers::pi / 2), 10.2f, {}});
    r.steps.push_back({JunctionType::kL, 0.f, 7.9f, {}});
    return r;
  }

  std::unique_ptr<LocalizeHandler> handler_;
};

TEST_F(LocalizeHandlerTest, TheTravelledPathComesFirst) {
  core::LocalizeReply reply = handler_->Handle(EndTeeEll());
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  EXPECT_EQ(reply.error, LocalizeError::kNone);
  ASSERT_FALSE(reply.hypotheses.empty());
  const core::PathHypothesis& best = reply.hypotheses[0];
  EXPECT_EQ(best.junction_ids, (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(best.edge_id, kEdge + 2);
  EXPECT_GT(best.weight, 0);
  EXPECT_LE(best.weight, 1);
  for (size_t i = 1; i < reply.hypotheses.size(); ++i) EXPECT_LE(reply.hypotheses[i].weight, best.weight);
  // At L 3, the end of the path.
  EXPECT_NEAR(best.x, 10, 0.5);
  EXPECT_NEAR(best.y, 8, 0.5);
}

TEST_F(LocalizeHandlerTest, AStartInsideACorridorAndAnEndInsideOneArePlaced) {
  // Started 3 m short of T 2 on the corridor from END 1 (its first node unseen: Eq. 1), turned
  // left there, and is now 3 m along the corridor to L 3.
  core::LocalizeRequest r;
  r.map_id = "floor";
  r.steps.push_back({JunctionType::kT, static_cast<float>(std::numbers::pi / 2), 3.f, {}});
  r.steps.push_back({JunctionType::kNone, 0.f, 3.f, {}});
  core::LocalizeReply reply = handler_->Handle(r);
  ASSERT_TRUE(reply.status.ok()) << reply.status.ToString();
  ASSERT_FALSE(reply.hypotheses.empty());
  const core::PathHypothesis& best = reply.hypotheses[0];
  EXPECT_EQ(best.junction_ids, (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_EQ(best.edge_id, kEdge + 2);
  EXPECT_NEAR(best.along_m, 3, 0.5);
  EXPECT_NEAR(best.x, 10, 0.5);
  EXPECT_NEAR(best.y, 3, 0.5);
}

TEST_F(LocalizeHandlerTest, UnknownMapAndNoLayerHaveTheirErrors) {
  core::LocalizeRequest r = EndTeeEll();
  r.map_id = "nowhere";
  core::LocalizeReply reply = handler_->Handle(r);
  EXPECT_EQ(reply.error, LocalizeError::kUnknownMap);
  EXPECT_EQ(reply.status.code(), ErrorCode::kNotFound);
  EXPECT_EQ(reply.status.message(), "unknown map 'nowhere'");
  r.map_id = "empty";
  reply = handler_->Handle(r);
  EXPECT_EQ(reply.error, LocalizeError::kNoJunctionLayer);
  EXPECT_EQ(reply.status.code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(reply.status.message(), HasSubstr("map 'empty' has no junction layer yet"));
  EXPECT_TRUE(reply.hypotheses.empty());
}

TEST_F(LocalizeHandlerTest, BadPathsAreRefusedWithTheirErrors) {
  core::LocalizeRequest empty = EndTeeEll();
  empty.steps.clear();
  EXPECT_EQ(handler_->Handle(empty).error, LocalizeError::kEmptyPath);
  core::LocalizeRequest nan = EndTeeEll();
  nan.steps[1].travelled_m = std::numeric_limits<float>::quiet_NaN();
  core::LocalizeReply reply = handler_->Handle(nan);
  EXPECT_EQ(reply.error, LocalizeError::kBadValue);
  EXPECT_EQ(reply.status.code(), ErrorCode::kInvalidArgument);
  core::LocalizeRequest long_path = EndTeeEll();
  long_path.steps.resize(64, long_path.steps[0]);
  EXPECT_EQ(handler_->Handle(long_path).error, LocalizeError::kTooLong);
  core::LocalizeRequest many = EndTeeEll();
  many.max_hypotheses = 33;
  reply = handler_->Handle(many);
  EXPECT_EQ(reply.error, LocalizeError::kBadRequest);
  EXPECT_THAT(reply.status.message(), HasSubstr("more than a reply holds (32)"));
}

TEST_F(LocalizeHandlerTest, TheMapIsKeptUntilItsLayerChanges) {
  ASSERT_FALSE(handler_->Handle(EndTeeEll()).hypotheses.empty());
  // A CROSS 5 north of L 3: stored, but no event yet, so queries still see the map they built.
  storage::PlaceGraphUpdate update;
  update.map_id = "floor";
  update.junctions.junctions = {{5, JunctionType::kCross, 10, 20, 3, 0}};
  update.junctions.edges = {Edge(4, 3, 5, 12)};
  Commit(std::move(update));
  core::LocalizeRequest further = EndTeeEll();
  further.steps[1].turn_rad = 0.f;
  further.steps.push_back({JunctionType::kCross, 0.f, 12.f, {}});
  auto ends_at_five = [](const core::LocalizeReply& reply) {
    return !reply.hypotheses.empty() && reply.hypotheses[0].junction_ids == std::vector<uint64_t>{1, 2, 3, 5};
  };
  EXPECT_FALSE(ends_at_five(handler_->Handle(further)));
  core::MapEvent event;
  event.map_id = "floor";
  event.entity = core::EntityKind::kJunction;
  event.entity_id = 5;
  handler_->OnMapEvent(event);
  EXPECT_TRUE(ends_at_five(handler_->Handle(further)));
}

}  // namespace
}  // namespace placegraph::daemon
