#include "client/export/export_graph.h"

#include <gtest/gtest.h>

#include "service/snapshot/snapshot_test_data.h"

namespace placegraph::exporting {
namespace {

TEST(BuildExportGraph, LivePlacesThenJunctionsAreTheNodes) {
  const snapshot::MapSnapshot s = snapshot::TestSnapshot();
  const ExportGraph g = BuildExportGraph(s);
  ASSERT_EQ(g.nodes.size(), 6u);  // places 1-3 (4 is merged), junctions 1-3
  EXPECT_EQ(g.nodes[0].id, 1u);
  EXPECT_EQ(g.nodes[0].x, 2.0);   // the place's centroid
  EXPECT_EQ(g.nodes[2].id, 3u);
  EXPECT_EQ(g.nodes[3].kind, core::NodeKind::kJunction);
  EXPECT_EQ(g.nodes[4].x, 8.0);   // junction 2's position
  EXPECT_EQ(NodeCategory(g.nodes[0]), "kitchen");
  EXPECT_EQ(NodeCategory(g.nodes[4]), "T junction");
}

TEST(BuildExportGraph, PlaceCorridorAndMembershipEdges) {
  const snapshot::MapSnapshot s = snapshot::TestSnapshot();
  const ExportGraph g = BuildExportGraph(s);
  // 2 place edges, 2 corridor edges, junctions 1 and 2 lie in place 2 (junction 3 in none).
  ASSERT_EQ(g.edges.size(), 6u);
  EXPECT_EQ(g.edges[1].kind, "STRONG");
  EXPECT_TRUE(g.edges[1].blocked);
  EXPECT_EQ(g.edges[2].kind, "CORRIDOR");
  EXPECT_EQ(g.edges[2].id, 1u);  // the junction layer's id, not the edge table's
  EXPECT_EQ(g.edges[2].length_m, 3.1);
  EXPECT_EQ(g.edges[4].kind, "MEMBERSHIP");
  EXPECT_EQ(g.nodes[g.edges[4].from].id, 1u);  // junction 1 ...
  EXPECT_EQ(g.nodes[g.edges[4].to].id, 2u);    // ... in place 2
  EXPECT_DOUBLE_EQ(g.edges[4].length_m, 3.0);
}

TEST(BuildExportGraph, EdgesOfAMergedPlaceAreLeftOut) {
  snapshot::MapSnapshot s = snapshot::TestSnapshot();
  s.place_edges.push_back({3, 3, 4, core::EdgeKind::kWeak, 1.0, 0, false});
  EXPECT_EQ(BuildExportGraph(s).edges.size(), 6u);
}

TEST(BuildExportGraph, BlocksRestrictionsAndTimesReachTheirEdges) {
  snapshot::MapSnapshot s = snapshot::TestSnapshot();
  s.blocked.push_back({core::kCorridorEdgeIdBase + 1, "pallet", 5});
  s.restrictions.push_back({"small-bot", 1, "ramp"});
  s.restrictions.push_back({"tall-bot", 1, "low door"});
  s.traversal_statistics.push_back({1, 3, 12.0, 1.5, 10.0, 14.0, 36.0, 438.0, {}});
  const ExportGraph g = BuildExportGraph(s);
  EXPECT_TRUE(g.edges[2].blocked);  // corridor edge 1
  EXPECT_EQ(g.edges[2].blocked_reason, "pallet");
  EXPECT_FALSE(g.edges[3].blocked);
  EXPECT_EQ(g.edges[0].restricted_for, "small-bot,tall-bot");  // place edge 1
  ASSERT_NE(g.edges[0].times, nullptr);
  EXPECT_EQ(g.edges[0].times->mean_s, 12.0);
  EXPECT_EQ(g.edges[2].times, nullptr);
}

}  // namespace
}  // namespace placegraph::exporting
