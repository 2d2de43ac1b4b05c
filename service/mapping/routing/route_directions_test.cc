#include "service/mapping/routing/route_directions.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::routing {
namespace {

using core::NodeKind;

TEST(TurnAt, LeftRightStraightAround) {
  const RouteOptions o;
  EXPECT_EQ(TurnAt({0, 0}, {1, 0}, {1, 1}, o), "turn left");
  EXPECT_EQ(TurnAt({0, 0}, {1, 0}, {1, -1}, o), "turn right");
  EXPECT_EQ(TurnAt({0, 0}, {1, 0}, {2, 0.1}, o), "go straight");
  EXPECT_EQ(TurnAt({0, 0}, {1, 0}, {0, 0.01}, o), "turn around");
}

// Corridor (place 1) -> T junction 12 -> kitchen (place 3) north of it, on a left turn.
TEST(Directions, ReadLikeAPersonWouldSayThem) {
  RouteGraph g;
  g.UpsertPlace(1, {0, 0}, {}, "corridor", {});
  g.UpsertJunction(12, core::JunctionType::kT, {4, 0}, 0);
  g.UpsertPlace(3, {4, 8.4}, {}, "kitchen", {});
  g.UpsertEdge({1, {NodeKind::kPlace, 1}, {NodeKind::kJunction, 12}, 4.0, false});
  g.UpsertEdge({2, {NodeKind::kJunction, 12}, {NodeKind::kPlace, 3}, 8.4, false});
  RouteSearch search;
  SearchQuery q;
  q.source = *g.IndexOf({NodeKind::kPlace, 1});
  q.goals = {*g.IndexOf({NodeKind::kPlace, 3})};
  auto path = search.Find(g, q);
  ASSERT_TRUE(path);
  std::vector<core::RouteStep> steps = Directions(g, *path, {}, 128);
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].instruction, "start at the corridor (place 1)");
  EXPECT_EQ(steps[1].instruction, "after 4.0 m, at T junction 12 turn left");
  EXPECT_EQ(steps[2].instruction, "8.4 m to the kitchen (place 3)");
  EXPECT_EQ(steps[2].edge_id, 2u);
  EXPECT_DOUBLE_EQ(steps[2].length_m, 8.4);
  EXPECT_EQ(steps[1].kind, NodeKind::kJunction);
  EXPECT_EQ(steps[1].node_id, 12u);
}

TEST(Directions, LongInstructionIsCutOnACharacterBoundary) {
  RouteGraph g;
  g.UpsertPlace(1, {0, 0}, {}, std::string(20, 'a') + "\xC3\xA9" + std::string(20, 'b'), {});
  SearchPath path;
  path.nodes = {0};
  std::vector<core::RouteStep> steps = Directions(g, path, {}, 34);
  EXPECT_EQ(steps[0].instruction, "start at the " + std::string(20, 'a'));
}

}  // namespace
}  // namespace placegraph::mapping::routing
