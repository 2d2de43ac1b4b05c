#include "service/mapping/routing/route_graph.h"

#include <gtest/gtest.h>

#include "service/core/junction_graph.h"

namespace placegraph::mapping::routing {
namespace {

using core::NodeKind;

void AddPlace(RouteGraph& g, uint64_t id, double x, double y, const std::string& category = "") {
  Eigen::AlignedBox2d extent(Eigen::Vector2d(x - 1, y - 1), Eigen::Vector2d(x + 1, y + 1));
  g.UpsertPlace(id, {x, y}, extent, category, {});
}

std::vector<uint32_t> Neighbours(const RouteGraph& g, uint32_t index) {
  std::vector<uint32_t> out;
  for (const Arc* a = g.ArcsBegin(index); a != g.ArcsEnd(index); ++a) out.push_back(a->target);
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RouteGraph, EdgesLinkBothEnds) {
  RouteGraph g;
  AddPlace(g, 1, 0, 0);
  AddPlace(g, 2, 3, 4);
  g.UpsertEdge({7, {NodeKind::kPlace, 1}, {NodeKind::kPlace, 2}, 0.0, false});
  const uint32_t a = *g.IndexOf({NodeKind::kPlace, 1}), b = *g.IndexOf({NodeKind::kPlace, 2});
  EXPECT_EQ(Neighbours(g, a), std::vector<uint32_t>{b});
  EXPECT_EQ(Neighbours(g, b), std::vector<uint32_t>{a});
  EXPECT_DOUBLE_EQ(g.edges()[*g.EdgeIndexOf(7)].length_m, 5.0);  // no length given: the straight one
}

TEST(RouteGraph, JunctionLinksToThePlaceItLiesIn) {
  RouteGraph g;
  AddPlace(g, 4, 0, 0);
  g.UpsertJunction(9, core::JunctionType::kT, {1, 0}, 4);
  const auto link = g.EdgeIndexOf(core::kMembershipEdgeIdBase + 9);
  ASSERT_TRUE(link);
  EXPECT_DOUBLE_EQ(g.edges()[*link].length_m, 1.0);
  // Moved to no place: the link goes.
  g.UpsertJunction(9, core::JunctionType::kT, {1, 0}, 0);
  EXPECT_FALSE(g.EdgeIndexOf(core::kMembershipEdgeIdBase + 9));
  EXPECT_EQ(g.live_edges(), 0u);
}

TEST(RouteGraph, RemovedNodeTakesItsEdges) {
  RouteGraph g;
  for (uint64_t id = 1; id <= 3; ++id) AddPlace(g, id, id, 0);
  g.UpsertEdge({1, {NodeKind::kPlace, 1}, {NodeKind::kPlace, 2}, 1.0, false});
  g.UpsertEdge({2, {NodeKind::kPlace, 2}, {NodeKind::kPlace, 3}, 1.0, false});
  g.RemoveNode({NodeKind::kPlace, 2});  // merged into another place
  EXPECT_FALSE(g.IndexOf({NodeKind::kPlace, 2}));
  EXPECT_EQ(g.live_edges(), 0u);
  EXPECT_TRUE(Neighbours(g, *g.IndexOf({NodeKind::kPlace, 1})).empty());
}

TEST(RouteGraph, EdgeWhoseEndsMovedIsRelinked) {
  RouteGraph g;
  for (uint64_t id = 1; id <= 3; ++id) AddPlace(g, id, id, 0);
  g.UpsertEdge({5, {NodeKind::kPlace, 1}, {NodeKind::kPlace, 2}, 1.0, false});
  g.UpsertEdge({5, {NodeKind::kPlace, 1}, {NodeKind::kPlace, 3}, 2.0, false});
  EXPECT_TRUE(Neighbours(g, *g.IndexOf({NodeKind::kPlace, 2})).empty());
  EXPECT_EQ(Neighbours(g, *g.IndexOf({NodeKind::kPlace, 1})), std::vector<uint32_t>{*g.IndexOf({NodeKind::kPlace, 3})});
  EXPECT_EQ(g.live_edges(), 1u);
}

TEST(RouteGraph, EdgeBeforeItsNodesArrivesWhenTheyDo) {
  RouteGraph g;
  g.UpsertEdge({5, {NodeKind::kPlace, 1}, {NodeKind::kPlace, 2}, 2.0, false});
  EXPECT_FALSE(g.IndexOf({NodeKind::kPlace, 1}));  // not live yet
  AddPlace(g, 1, 0, 0);
  EXPECT_TRUE(Neighbours(g, *g.IndexOf({NodeKind::kPlace, 1})).empty()) << "no arc to a place not known yet";
  EXPECT_EQ(g.live_edges(), 0u);
  AddPlace(g, 2, 2, 0);
  EXPECT_EQ(Neighbours(g, *g.IndexOf({NodeKind::kPlace, 1})).size(), 1u);
  EXPECT_DOUBLE_EQ(g.edges()[*g.EdgeIndexOf(5)].length_m, 2.0);
}

TEST(RouteGraph, JunctionBeforeItsPlaceLinksWhenThePlaceArrives) {
  RouteGraph g;
  g.UpsertJunction(9, core::JunctionType::kL, {1, 0}, 4);
  EXPECT_FALSE(g.EdgeIndexOf(core::kMembershipEdgeIdBase + 9));
  AddPlace(g, 4, 0, 0);
  EXPECT_TRUE(g.EdgeIndexOf(core::kMembershipEdgeIdBase + 9));
}

TEST(RouteGraph, BlockedCountFollowsEdges) {
  RouteGraph g;
  AddPlace(g, 1, 0, 0);
  AddPlace(g, 2, 1, 0);
  g.UpsertEdge({5, {NodeKind::kPlace, 1}, {NodeKind::kPlace, 2}, 1.0, false});
  EXPECT_TRUE(g.SetBlocked(5, true));
  EXPECT_EQ(g.blocked_edges(), 1u);
  g.RemoveEdge(5);
  EXPECT_EQ(g.blocked_edges(), 0u);
  EXPECT_FALSE(g.SetBlocked(5, true));
}

TEST(RouteGraph, ManyChangesKeepAdjacencyRightAndCompact) {
  RouteGraph g;
  constexpr uint64_t kNodes = 2000;
  for (uint64_t id = 1; id <= kNodes; ++id) AddPlace(g, id, id, 0);
  for (uint64_t id = 1; id < kNodes; ++id) g.UpsertEdge({id, {NodeKind::kPlace, id}, {NodeKind::kPlace, id + 1}, 1.0, false});
  for (uint64_t id = 1; id < kNodes; id += 2) g.RemoveEdge(id);
  g.Compact();
  EXPECT_EQ(g.live_edges(), (kNodes - 1) / 2);
  EXPECT_LE(g.arc_slots(), 2 * (2 * g.live_edges() + kNodes));
  // Node 2 kept only edge 2 (to node 3).
  EXPECT_EQ(Neighbours(g, *g.IndexOf({NodeKind::kPlace, 2})), std::vector<uint32_t>{*g.IndexOf({NodeKind::kPlace, 3})});
}

TEST(RouteGraph, HugeIdDoesNotAliasAStoredNode) {
  RouteGraph g;
  AddPlace(g, 5, 0, 0);
  EXPECT_FALSE(g.IndexOf({NodeKind::kPlace, (uint64_t{1} << 63) + 5}));
}

TEST(RouteGraph, CategoriesAndClasses) {
  RouteGraph g;
  std::array<uint32_t, core::kObjectClassCount> counts{};
  counts[72] = 1;  // refrigerator
  g.UpsertPlace(3, {0, 0}, {}, "kitchen", counts);
  const RouteNode& n = g.nodes()[*g.IndexOf({NodeKind::kPlace, 3})];
  EXPECT_TRUE(n.HasClass(72));
  EXPECT_FALSE(n.HasClass(71));
  EXPECT_EQ(g.categories()[n.category], "kitchen");
  EXPECT_FALSE(g.CategoryIndex("office"));
}

}  // namespace
}  // namespace placegraph::mapping::routing
