#include "service/mapping/routing/localizable_cost.h"

#include <gtest/gtest.h>

#include "service/core/junction_graph.h"
#include "service/mapping/routing/route_search.h"

namespace placegraph::mapping::routing {
namespace {

using core::JunctionType;
using core::NodeKind;

constexpr uint64_t kC = core::kCorridorEdgeIdBase;
NodeRef J(uint64_t id) { return {NodeKind::kJunction, id}; }

// T 1 to T 3 two ways: north through 2 (10 m + 10 m, corridors no traversal tells apart) or
// south through 4 (12 m + 12 m, corridors W always tells apart). Junction 1 lies in place 7.
RouteGraph TwoWays() {
  RouteGraph g;
  g.UpsertPlace(7, {0, 0}, {}, "", {});
  g.UpsertJunction(1, JunctionType::kT, {0, 0}, 7);
  g.UpsertJunction(2, JunctionType::kL, {10, 1}, 0);
  g.UpsertJunction(3, JunctionType::kT, {20, 0}, 0);
  g.UpsertJunction(4, JunctionType::kL, {10, -6}, 0);
  g.UpsertEdge({kC + 1, J(1), J(2), 10.0, false});
  g.UpsertEdge({kC + 2, J(2), J(3), 10.0, false});
  g.UpsertEdge({kC + 3, J(1), J(4), 12.0, false});
  g.UpsertEdge({kC + 4, J(4), J(3), 12.0, false});
  return g;
}

const std::unordered_map<uint64_t, double> kSeparations = {{kC + 1, 0.0}, {kC + 2, 0.0}, {kC + 3, 1.0}, {kC + 4, 1.0}};

TEST(LocalizableCost, CorridorsCostByTheirSeparationOtherEdgesByWhatTheyAre) {
  RouteGraph g = TwoWays();
  g.UpsertPlace(8, {0, 5}, {}, "", {});
  g.UpsertEdge({78, {NodeKind::kPlace, 7}, {NodeKind::kPlace, 8}, 5.0, false});
  const std::vector<double> costs = LocalizableEdgeCosts(g, kSeparations, 1.5);
  ASSERT_EQ(costs.size(), g.edges().size());
  for (size_t i = 0; i < costs.size(); ++i) {
    const RouteEdge& e = g.edges()[i];
    double expected = e.length_m * 2.5;  // a place edge, or a corridor W cannot tell apart (s = 0)
    if (e.id == kC + 3 || e.id == kC + 4 || e.id >= core::kMembershipEdgeIdBase) expected = e.length_m;
    EXPECT_DOUBLE_EQ(costs[i], expected) << e.id;
  }
}

TEST(LocalizableCost, RoutesTakeTheLongerWayARobotCanLocalizeAlong) {
  const RouteGraph g = TwoWays();
  SearchQuery q;
  q.source = *g.IndexOf(J(1));
  q.goals = {*g.IndexOf(J(3))};
  RouteSearch search;
  std::optional<SearchPath> shortest = search.Find(g, q);
  ASSERT_TRUE(shortest);
  EXPECT_EQ(g.nodes()[shortest->nodes[1]].ref, J(2));
  const std::vector<double> costs = LocalizableEdgeCosts(g, kSeparations, 1.0);
  q.edge_costs = &costs;
  std::optional<SearchPath> localizable = search.Find(g, q);
  ASSERT_TRUE(localizable);
  EXPECT_EQ(g.nodes()[localizable->nodes[1]].ref, J(4));
  EXPECT_DOUBLE_EQ(localizable->length_m, 24.0);
  // With κ = 0 the cost is the length again.
  const std::vector<double> plain = LocalizableEdgeCosts(g, kSeparations, 0.0);
  q.edge_costs = &plain;
  EXPECT_EQ(g.nodes()[search.Find(g, q)->nodes[1]].ref, J(2));
}

}  // namespace
}  // namespace placegraph::mapping::routing
