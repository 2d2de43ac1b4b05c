#include "service/mapping/routing/route_search.h"

#include <random>

#include <gtest/gtest.h>

namespace placegraph::mapping::routing {
namespace {

using core::NodeKind;

NodeRef P(uint64_t id) { return {NodeKind::kPlace, id}; }

void AddPlace(RouteGraph& g, uint64_t id, double x, double y) { g.UpsertPlace(id, {x, y}, {}, "", {}); }

// 1 - 2 - 3 in a line (1 m each) and 1 - 4 - 3 around (3 m each).
RouteGraph Diamond() {
  RouteGraph g;
  AddPlace(g, 1, 0, 0);
  AddPlace(g, 2, 1, 0);
  AddPlace(g, 3, 2, 0);
  AddPlace(g, 4, 1, 2);
  g.UpsertEdge({12, P(1), P(2), 1.0, false});
  g.UpsertEdge({23, P(2), P(3), 1.0, false});
  g.UpsertEdge({14, P(1), P(4), 3.0, false});
  g.UpsertEdge({43, P(4), P(3), 3.0, false});
  return g;
}

SearchQuery Query(const RouteGraph& g, uint64_t from, uint64_t to) {
  SearchQuery q;
  q.source = *g.IndexOf(P(from));
  q.goals = {*g.IndexOf(P(to))};
  return q;
}

std::vector<uint64_t> Ids(const RouteGraph& g, const SearchPath& p) {
  std::vector<uint64_t> out;
  for (uint32_t n : p.nodes) out.push_back(g.nodes()[n].ref.id);
  return out;
}

TEST(RouteSearch, FindsTheShortestPath) {
  RouteGraph g = Diamond();
  RouteSearch search;
  auto path = search.Find(g, Query(g, 1, 3));
  ASSERT_TRUE(path);
  EXPECT_EQ(Ids(g, *path), (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(path->length_m, 2.0);
}

TEST(RouteSearch, AvoidsANode) {
  RouteGraph g = Diamond();
  RouteSearch search;
  SearchQuery q = Query(g, 1, 3);
  q.avoid_nodes = {*g.IndexOf(P(2))};
  auto path = search.Find(g, q);
  ASSERT_TRUE(path);
  EXPECT_EQ(Ids(g, *path), (std::vector<uint64_t>{1, 4, 3}));
  EXPECT_DOUBLE_EQ(path->length_m, 6.0);
}

TEST(RouteSearch, AvoidsBlockedEdgesUnlessToldNotTo) {
  RouteGraph g = Diamond();
  g.SetBlocked(23, true);
  RouteSearch search;
  EXPECT_EQ(Ids(g, *search.Find(g, Query(g, 1, 3))), (std::vector<uint64_t>{1, 4, 3}));
  SearchQuery q = Query(g, 1, 3);
  q.avoid_blocked = false;
  EXPECT_EQ(Ids(g, *search.Find(g, q)), (std::vector<uint64_t>{1, 2, 3}));
}

TEST(RouteSearch, RobotRestrictionsApplyToThatRobotOnly) {
  RouteGraph g = Diamond();
  g.SetRestrictions("narrow-bot", {12});
  RouteSearch search;
  SearchQuery q = Query(g, 1, 3);
  q.restricted = g.RestrictionsOf("narrow-bot");
  EXPECT_EQ(Ids(g, *search.Find(g, q)), (std::vector<uint64_t>{1, 4, 3}));
  q.restricted = g.RestrictionsOf("other-bot");
  EXPECT_EQ(Ids(g, *search.Find(g, q)), (std::vector<uint64_t>{1, 2, 3}));
}

TEST(RouteSearch, EdgeCostsOverrideLengthWhereGiven) {
  RouteGraph g = Diamond();
  RouteSearch search;
  SearchQuery q = Query(g, 1, 3);
  q.cost_per_metre = 1.25;  // s per m
  std::vector<double> costs(g.edges().size(), -1.0);
  costs[*g.EdgeIndexOf(23)] = 100.0;  // learned: slow in practice
  q.edge_costs = &costs;
  auto path = search.Find(g, q);
  ASSERT_TRUE(path);
  EXPECT_EQ(Ids(g, *path), (std::vector<uint64_t>{1, 4, 3}));
  EXPECT_DOUBLE_EQ(path->cost, 6.0 * 1.25);  // unlearned edges at length times cost_per_metre
  costs[*g.EdgeIndexOf(23)] = 1.0;
  path = search.Find(g, q);
  EXPECT_EQ(Ids(g, *path), (std::vector<uint64_t>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(path->cost, 1.25 + 1.0);
}

TEST(RouteSearch, NoRouteWhenCutOff) {
  RouteGraph g = Diamond();
  RouteSearch search;
  SearchQuery q = Query(g, 1, 3);
  q.avoid_edges = {*g.EdgeIndexOf(23), *g.EdgeIndexOf(43)};
  EXPECT_FALSE(search.Find(g, q));
}

// The bidirectional Dijkstra starts its backward side from every goal: the route ends at the
// goal nearest the source, whichever side reached it.
TEST(RouteSearch, SeveralGoalsOnALineEndAtTheNearestOne) {
  RouteGraph g;
  for (uint64_t i = 1; i <= 6; ++i) AddPlace(g, i, static_cast<double>(i), 0);
  for (uint64_t i = 1; i < 6; ++i) g.UpsertEdge({i, P(i), P(i + 1), 1.0, false});
  RouteSearch search;
  SearchQuery q;
  q.source = *g.IndexOf(P(3));
  q.goals = {*g.IndexOf(P(1)), *g.IndexOf(P(6))};
  auto path = search.Find(g, q);
  ASSERT_TRUE(path);
  EXPECT_EQ(Ids(g, *path), (std::vector<uint64_t>{3, 2, 1}));
  EXPECT_DOUBLE_EQ(path->cost, 2.0);
}

TEST(RouteSearch, SeveralGoalsEndAtTheNearest) {
  RouteGraph g = Diamond();
  RouteSearch search;
  SearchQuery q;
  q.source = *g.IndexOf(P(1));
  q.goals = {*g.IndexOf(P(3)), *g.IndexOf(P(4))};
  auto path = search.Find(g, q);
  ASSERT_TRUE(path);
  EXPECT_EQ(Ids(g, *path), (std::vector<uint64_t>{1, 2, 3}));
}

TEST(RouteSearch, SourceThatIsTheGoalIsARouteOfOneNode) {
  RouteGraph g = Diamond();
  RouteSearch search;
  auto path = search.Find(g, Query(g, 2, 2));
  ASSERT_TRUE(path);
  EXPECT_EQ(Ids(g, *path), std::vector<uint64_t>{2});
  EXPECT_EQ(path->length_m, 0);
}

// The textbook O(V^2) Dijkstra, for reference.
double ReferenceCost(const RouteGraph& g, uint32_t s, uint32_t t) {
  const size_t n = g.nodes().size();
  std::vector<double> d(n, 1e300);
  std::vector<bool> done(n, false);
  d[s] = 0;
  for (size_t k = 0; k < n; ++k) {
    uint32_t u = kNoIndex;
    for (uint32_t i = 0; i < n; ++i) {
      if (!done[i] && (u == kNoIndex || d[i] < d[u])) u = i;
    }
    if (u == kNoIndex || d[u] >= 1e300) break;
    done[u] = true;
    for (const RouteEdge& e : g.edges()) {
      if (!e.live) continue;
      if (e.a == u) d[e.b] = std::min(d[e.b], d[u] + e.length_m);
      if (e.b == u) d[e.a] = std::min(d[e.a], d[u] + e.length_m);
    }
  }
  return d[t];
}

// A random geometric graph: edge length at least the straight distance (as walked lengths are),
// sometimes much more; some edges removed and re-added so the adjacency has moved runs.
RouteGraph RandomGraph(std::mt19937& rng, int n) {
  RouteGraph g;
  std::uniform_real_distribution<double> coord(0, 100), detour(1.0, 2.0);
  std::uniform_int_distribution<int> pick(1, n);
  for (int i = 1; i <= n; ++i) AddPlace(g, i, coord(rng), coord(rng));
  uint64_t edge = 1;
  for (int k = 0; k < 3 * n; ++k) {
    const int a = pick(rng), b = pick(rng);
    if (a == b) continue;
    const double straight = (g.nodes()[*g.IndexOf(P(a))].position - g.nodes()[*g.IndexOf(P(b))].position).norm();
    g.UpsertEdge({edge++, P(a), P(b), straight * detour(rng), false});
  }
  for (uint64_t e = 1; e < edge; e += 5) g.RemoveEdge(e);
  return g;
}

TEST(RouteSearch, AStarCostsWhatDijkstraCostsOnRandomGraphs) {
  std::mt19937 rng(21);
  RouteSearch search;
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    RouteGraph g = RandomGraph(rng, 200);
    std::uniform_int_distribution<uint32_t> node(0, 199);
    for (int q = 0; q < 20; ++q) {
      SearchQuery query;
      query.source = node(rng);
      query.goals = {node(rng)};
      query.algorithm = SearchAlgorithm::kDijkstra;
      auto dijkstra = search.Find(g, query);
      query.algorithm = SearchAlgorithm::kAStar;
      auto astar = search.Find(g, query);
      const double reference = ReferenceCost(g, query.source, query.goals[0]);
      ASSERT_EQ(dijkstra.has_value(), reference < 1e300);
      ASSERT_EQ(astar.has_value(), dijkstra.has_value());
      if (!dijkstra) continue;
      EXPECT_NEAR(dijkstra->cost, reference, 1e-9);
      EXPECT_NEAR(astar->cost, dijkstra->cost, 1e-9);
      // Both paths walk the graph: each edge joins its two nodes and the lengths add up.
      for (const SearchPath* p : {&*dijkstra, &*astar}) {
        ASSERT_EQ(p->edges.size() + 1, p->nodes.size());
        EXPECT_EQ(p->nodes.front(), query.source);
        EXPECT_EQ(p->nodes.back(), query.goals[0]);
        double length = 0;
        for (size_t i = 0; i < p->edges.size(); ++i) {
          const RouteEdge& e = g.edges()[p->edges[i]];
          EXPECT_TRUE((e.a == p->nodes[i] && e.b == p->nodes[i + 1]) || (e.b == p->nodes[i] && e.a == p->nodes[i + 1]));
          length += e.length_m;
        }
        EXPECT_NEAR(p->length_m, length, 1e-9);
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(RouteSearch, AStarStaysExactWhenAnEdgeIsShorterThanItsStraightLine) {
  // A corridor's walked length can come out below the distance of its junctions' centroids.
  RouteGraph g;
  AddPlace(g, 1, 0, 0);
  AddPlace(g, 2, 10, 0);
  AddPlace(g, 3, 5, 1);
  g.UpsertEdge({1, P(1), P(2), 4.0, false});  // ratio 0.4
  g.UpsertEdge({2, P(1), P(3), 5.2, false});
  g.UpsertEdge({3, P(3), P(2), 5.2, false});
  RouteSearch search;
  SearchQuery q = Query(g, 1, 2);
  EXPECT_DOUBLE_EQ(search.Find(g, q)->cost, 4.0);
  EXPECT_LE(g.min_length_ratio(), 0.4);
}

}  // namespace
}  // namespace placegraph::mapping::routing
