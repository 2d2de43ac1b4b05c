#include "client/eval/true_corridor_graph.h"

#include <gtest/gtest.h>

#include "client/eval/eval_test_data.h"
#include "client/eval/localization_test_data.h"

namespace placegraph::eval {
namespace {

using testing::kEast;
using testing::kNorth;
using testing::kTee;
using testing::kWest;

TEST(BuildTrueCorridorGraph, JoinsEachEndOfATeeToItsMiddleOnly) {
  testing::TempDir dir;
  const sim::World world = testing::TCorridorWorld(dir.path());
  const TrueCorridorGraph graph = testing::TCorridorGraph(world);
  ASSERT_EQ(graph.edges.size(), 3u);
  for (const size_t end : {kWest, kEast, kNorth}) {
    const size_t e = testing::EdgeBetween(graph, end, kTee);
    ASSERT_LT(e, graph.edges.size()) << "no edge from node " << end << " to the T";
    EXPECT_EQ(graph.incident[end].size(), 1u);
  }
  EXPECT_EQ(graph.incident[kTee].size(), 3u);
  // Straight-line distances 9 m; the path keeps to the corridor and runs cell by cell.
  EXPECT_NEAR(graph.edges[testing::EdgeBetween(graph, kWest, kTee)].length_m, 9.0, 0.6);
  EXPECT_NEAR(graph.edges[testing::EdgeBetween(graph, kNorth, kTee)].length_m, 9.0, 0.6);
}

TEST(BuildTrueCorridorGraph, PathKeepsToTheCorridorMiddle) {
  testing::TempDir dir;
  const sim::World world = testing::TCorridorWorld(dir.path());
  const TrueCorridorGraph graph = testing::TCorridorGraph(world);
  const TrueCorridorEdge& edge = graph.edges[testing::EdgeBetween(graph, kWest, kTee)];
  for (const Eigen::Vector2d& p : edge.path) EXPECT_NEAR(p.y(), 5.0, 0.3) << "at x " << p.x();
}

TEST(BuildTrueCorridorGraph, AJunctionInAWallHasNoEdge) {
  testing::TempDir dir;
  const sim::World world = testing::TCorridorWorld(dir.path());
  std::vector<JunctionPoint> junctions = testing::TCorridorJunctions();
  junctions.push_back({core::JunctionType::kL, {3.0, 11.0}});  // 4 m from any free cell
  auto graph = BuildTrueCorridorGraph(world, junctions, {world.labels.LabelAt(Eigen::Vector2d(10, 5))}, {});
  ASSERT_TRUE(graph.ok());
  EXPECT_TRUE(graph->incident.back().empty());
  EXPECT_EQ(graph->edges.size(), 3u);
}

TEST(BuildTrueCorridorGraph, RefusesANegativeClearance) {
  testing::TempDir dir;
  const sim::World world = testing::TCorridorWorld(dir.path());
  TrueCorridorGraphOptions options;
  options.clearance_m = -1;
  auto graph = BuildTrueCorridorGraph(world, testing::TCorridorJunctions(), {1}, options);
  EXPECT_EQ(graph.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(graph.status().message().find("clearance_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::eval
