#include "client/eval/corridor_walk.h"

#include <numbers>
#include <gtest/gtest.h>

#include "client/eval/eval_test_data.h"
#include "client/eval/localization_test_data.h"

namespace placegraph::eval {
namespace {

using testing::kEast;
using testing::kNorth;
using testing::kTee;
using testing::kWest;

class CorridorWalkTest : public ::testing::Test {
 protected:
  testing::TempDir dir_;
  sim::World world_ = testing::TCorridorWorld(dir_.path());
  TrueCorridorGraph graph_ = testing::TCorridorGraph(world_);
  size_t west_ = testing::EdgeBetween(graph_, kWest, kTee);
  size_t north_ = testing::EdgeBetween(graph_, kNorth, kTee);
};

TEST_F(CorridorWalkTest, FromANodeVisitsEachNodeAtItsPose) {
  auto walk = MakeCorridorWalk(graph_, kWest, {west_, north_}, false, 0, 0.5);
  ASSERT_TRUE(walk.ok()) << walk.status().ToString();
  EXPECT_EQ(walk->nodes, (std::vector<size_t>{kWest, kTee, kNorth}));
  ASSERT_EQ(walk->node_poses.size(), 2u);
  EXPECT_TRUE(walk->poses[0].position.isApprox(graph_.nodes[kWest].position));
  EXPECT_TRUE(walk->poses[walk->node_poses[0]].position.isApprox(graph_.nodes[kTee].position));
  EXPECT_TRUE(walk->poses.back().position.isApprox(graph_.nodes[kNorth].position));
  // About 18 m at 0.5 m a pose; facing east arriving at the T, north at the end.
  EXPECT_NEAR(static_cast<double>(walk->poses.size()), 37.0, 3.0);
  EXPECT_NEAR(walk->poses[walk->node_poses[0]].yaw, 0.0, 0.2);
  EXPECT_NEAR(walk->poses.back().yaw, std::numbers::pi / 2, 0.2);
  for (size_t i = 1; i < walk->poses.size(); ++i) {
    EXPECT_LE((walk->poses[i].position - walk->poses[i - 1].position).norm(), 0.5 + 1e-6);
  }
}

TEST_F(CorridorWalkTest, StartedInsideBeginsPartWayAlongTheEdge) {
  auto walk = MakeCorridorWalk(graph_, kWest, {west_}, true, 0.5, 0.5);
  ASSERT_TRUE(walk.ok());
  EXPECT_TRUE(walk->starts_inside);
  EXPECT_EQ(walk->nodes, (std::vector<size_t>{kWest, kTee}));
  EXPECT_NEAR(walk->poses[0].position.x(), 5.5, 0.4);
}

TEST_F(CorridorWalkTest, RefusesEdgesThatDoNotJoin) {
  const size_t east = testing::EdgeBetween(graph_, kEast, kTee);
  auto walk = MakeCorridorWalk(graph_, kWest, {east}, false, 0, 0.5);
  EXPECT_EQ(walk.status().code(), ErrorCode::kInvalidArgument);
}

TEST_F(CorridorWalkTest, DrawnWalksNeverTurnBackAndStopAtDeadEnds) {
  sim::Rng rng(7);
  CorridorWalkOptions options;
  for (int i = 0; i < 50; ++i) {
    auto walk = DrawCorridorWalk(graph_, options, rng);
    ASSERT_TRUE(walk.ok());
    // On a T every walk is at most two edges: end to T to another end.
    EXPECT_LE(walk->segments(), 2u);
    for (size_t s = 1; s < walk->segments(); ++s) EXPECT_NE(walk->edges[s], walk->edges[s - 1]);
  }
}

}  // namespace
}  // namespace placegraph::eval
