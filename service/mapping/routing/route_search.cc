#include "service/mapping/routing/route_search.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace placegraph::mapping::routing {

void RouteSearch::Prepare(size_t nodes, size_t edges) {
  if (labels_.size() < nodes) {
    labels_.resize(nodes);
    two_way_.resize(nodes);
    node_ban_.resize(nodes, 0);
  }
  if (edge_ban_.size() < edges) edge_ban_.resize(edges, 0);
  if (++generation_ == 0) {  // wrapped: stale stamps could read as this query's
    for (Label& l : labels_) l.stamp = 0;
    for (TwoWayLabel& l : two_way_) l.stamp[0] = l.stamp[1] = 0;
    std::fill(node_ban_.begin(), node_ban_.end(), 0);
    std::fill(edge_ban_.begin(), edge_ban_.end(), 0);
    generation_ = 1;
  }
  frontier_.Reserve(nodes);
  frontier_.Clear();
  back_frontier_.Reserve(nodes);
  back_frontier_.Clear();
}

template <bool kBans>
uint32_t RouteSearch::AStar(const RouteGraph& graph, const SearchQuery& query, size_t& settled) {
  const auto& nodes = graph.nodes();
  const uint32_t gen = generation_;
  const double cost_per_metre = query.cost_per_metre;
  const Eigen::Vector2d target = query.goals.empty() ? Eigen::Vector2d::Zero() : nodes[query.goals[0]].position;
  const double h_scale = graph.min_length_ratio() * cost_per_metre;
  auto heuristic = [&](uint32_t n) { return h_scale * (nodes[n].position - target).norm(); };
  const uint32_t goal = query.goals[0];
  Label* labels = labels_.data();
  const uint32_t* edge_ban = edge_ban_.data();
  const uint32_t* node_ban = node_ban_.data();
  frontier_.PushOrDecrease(query.source, heuristic(query.source));
  // Each node is queued once (decrease-key) and, the heuristic being consistent, settled once:
  // what is popped is final, so nothing popped needs checking again.
  while (!frontier_.empty()) {
    const uint32_t u = frontier_.PopMin();
    const double du = labels[u].dist;
    ++settled;
    if (u == goal) return u;
    if (!frontier_.empty()) __builtin_prefetch(graph.ArcsBegin(frontier_.MinNode()));  // as SettleNext does
    for (const Arc* a = graph.ArcsBegin(u), *end = graph.ArcsEnd(u); a != end; ++a) {
      const uint32_t v = a->target;
      if (kBans && (edge_ban[a->edge] == gen || node_ban[v] == gen)) continue;
      const double dv = du + a->length_m * cost_per_metre;
      Label& lv = labels[v];
      if (lv.stamp == gen && dv >= lv.dist) continue;
      lv = {dv, gen, a->edge};
      frontier_.PushOrDecrease(v, dv + heuristic(v));
    }
  }
  return kNoIndex;
}

template <bool kBans, bool kCosts>
RouteSearch::Meeting RouteSearch::RunBothWays(const RouteGraph& graph, const SearchQuery& query, size_t& settled) {
  const uint32_t gen = generation_;
  TwoWayLabel* labels = two_way_.data();
  Meeting best;
  labels[query.source].Set(0, 0.0, gen, kNoIndex);
  frontier_.PushOrDecrease(query.source, 0.0);
  for (uint32_t g : query.goals) {
    labels[g].Set(1, 0.0, gen, kNoIndex);
    back_frontier_.PushOrDecrease(g, 0.0);
    if (g == query.source) best = {g, 0.0};
  }
  // The side with the smaller frontier goes on; once the two nearest unsettled keys sum to the
  // best meeting found, no path through anything unsettled can be cheaper.
  while (!frontier_.empty() && !back_frontier_.empty()) {
    const double forward_top = frontier_.MinKey(), backward_top = back_frontier_.MinKey();
    if (forward_top + backward_top >= best.cost) break;
    if (frontier_.size() <= back_frontier_.size()) {
      SettleNext<0, kBans, kCosts>(graph, query, backward_top, best);
    } else {
      SettleNext<1, kBans, kCosts>(graph, query, forward_top, best);
    }
    ++settled;
  }
  return best;
}

template <int kSide, bool kBans, bool kCosts>
void RouteSearch::SettleNext(const RouteGraph& graph, const SearchQuery& query, double other_top, Meeting& best) {
  constexpr int kOther = 1 - kSide;
  FrontierHeap& frontier = kSide == 0 ? frontier_ : back_frontier_;
  const FrontierHeap& other = kSide == 0 ? back_frontier_ : frontier_;
  const uint32_t gen = generation_;
  const double cost_per_metre = query.cost_per_metre;
  const double* costs = kCosts ? query.edge_costs->data() : nullptr;
  const size_t cost_count = kCosts ? query.edge_costs->size() : 0;
  const uint32_t* edge_ban = edge_ban_.data();
  const uint32_t* node_ban = node_ban_.data();
  TwoWayLabel* labels = two_way_.data();
  const uint32_t u = frontier.PopMin();
  // The search waits on memory: fetch the arcs of the node this side likely settles next while
  // u's arcs are relaxed.
  if (!frontier.empty()) __builtin_prefetch(graph.ArcsBegin(frontier.MinNode()));
  const double du = labels[u].dist[kSide];
  for (const Arc* a = graph.ArcsBegin(u), *end = graph.ArcsEnd(u); a != end; ++a) {
    const uint32_t v = a->target;
    if (kBans && (edge_ban[a->edge] == gen || node_ban[v] == gen)) continue;
    double w = a->length_m * cost_per_metre;
    if (kCosts && a->edge < cost_count && costs[a->edge] >= 0) w = costs[a->edge];
    const double dv = du + w;
    TwoWayLabel& lv = labels[v];
    if (lv.stamp[kSide] == gen && dv >= lv.dist[kSide]) continue;
    lv.Set(kSide, dv, gen, a->edge);
    if (lv.stamp[kOther] == gen) {
      if (dv + lv.dist[kOther] < best.cost) best = {v, dv + lv.dist[kOther]};
      // Settled by the other side: its way on to the other end is known exactly, so a path
      // through v is the meeting just noted; searching on from v finds nothing cheaper.
      if (!other.Contains(v)) continue;
    }
    frontier.PushOrDecrease(v, dv);
  }
}

std::optional<SearchPath> RouteSearch::Find(const RouteGraph& graph, const SearchQuery& query) {
  const auto& nodes = graph.nodes();
  const auto& edges = graph.edges();
  assert(query.source < nodes.size());
  Prepare(nodes.size(), edges.size());
  const uint32_t gen = generation_;

  bool any_ban = false;
  for (uint32_t n : query.avoid_nodes) node_ban_[n] = gen, any_ban = true;
  for (uint32_t g : query.goals) {
    assert(g < nodes.size());
    node_ban_[g] = 0;  // a goal is never avoided
  }
  node_ban_[query.source] = 0;
  for (uint32_t e : query.avoid_edges) edge_ban_[e] = gen, any_ban = true;
  if (query.restricted) {
    for (uint64_t id : *query.restricted) {
      if (auto e = graph.EdgeIndexOf(id)) edge_ban_[*e] = gen, any_ban = true;
    }
  }
  if (query.avoid_blocked && graph.blocked_edges() > 0) {
    any_ban = true;
    for (uint32_t e = 0; e < edges.size(); ++e) {
      if (edges[e].live && edges[e].blocked) edge_ban_[e] = gen;
    }
  }
  const std::vector<double>* costs = query.edge_costs;

  const bool astar = query.algorithm == SearchAlgorithm::kAStar && query.goals.size() == 1 && !costs;
  labels_[query.source] = {0, gen, kNoIndex};
  size_t settled = 0;
  if (!astar) return BothWays(graph, query, any_ban);
  // One loop per case, so the common one (no bans) tests nothing per arc.
  const uint32_t reached = any_ban ? AStar<true>(graph, query, settled) : AStar<false>(graph, query, settled);
  if (reached == kNoIndex) return std::nullopt;

  SearchPath path;
  const Label* labels = labels_.data();
  path.cost = labels[reached].dist;
  path.settled = settled;
  AppendForward(graph, query.source, reached, path);
  return path;
}

std::optional<SearchPath> RouteSearch::BothWays(const RouteGraph& graph, const SearchQuery& query, bool any_ban) {
  size_t settled = 0;
  Meeting m;
  if (query.edge_costs) {
    m = any_ban ? RunBothWays<true, true>(graph, query, settled) : RunBothWays<false, true>(graph, query, settled);
  } else {
    m = any_ban ? RunBothWays<true, false>(graph, query, settled) : RunBothWays<false, false>(graph, query, settled);
  }
  if (m.node == kNoIndex) return std::nullopt;
  SearchPath path;
  path.cost = m.cost;
  path.settled = settled;
  // Back from the meeting node to the source, then on from it to the goal the backward side
  // started from.
  const auto& edges = graph.edges();
  auto step = [&](uint32_t n, uint32_t e) { return edges[e].a == n ? edges[e].b : edges[e].a; };
  for (uint32_t n = m.node; two_way_[n].parent[0] != kNoIndex;) {
    const uint32_t e = two_way_[n].parent[0];
    path.nodes.push_back(n);
    path.edges.push_back(e);
    path.length_m += edges[e].length_m;
    n = step(n, e);
  }
  path.nodes.push_back(query.source);
  std::reverse(path.nodes.begin(), path.nodes.end());
  std::reverse(path.edges.begin(), path.edges.end());
  for (uint32_t n = m.node; two_way_[n].parent[1] != kNoIndex;) {
    const uint32_t e = two_way_[n].parent[1];
    n = step(n, e);
    path.edges.push_back(e);
    path.nodes.push_back(n);
    path.length_m += edges[e].length_m;
  }
  return path;
}

void RouteSearch::AppendForward(const RouteGraph& graph, uint32_t source, uint32_t to, SearchPath& path) const {
  const auto& edges = graph.edges();
  const Label* labels = labels_.data();
  const uint32_t reached = to;
  for (uint32_t n = reached; n != source;) {
    const uint32_t e = labels[n].parent_edge;
    path.nodes.push_back(n);
    path.edges.push_back(e);
    path.length_m += edges[e].length_m;
    n = edges[e].a == n ? edges[e].b : edges[e].a;
  }
  path.nodes.push_back(source);
  std::reverse(path.nodes.begin(), path.nodes.end());
  std::reverse(path.edges.begin(), path.edges.end());
}

}  // namespace placegraph::mapping::routing
