#include "service/mapping/routing/route_search.h"

#include <algorithm>
#include <cassert>
#include <limits>

namespace placegraph::mapping::routing {

void RouteSearch::Prepare(size_t nodes, size_t edges) {
  if (labels_.size() < nodes) {
    labels_.resize(nodes);
    node_ban_.resize(nodes, 0);
    goal_.resize(nodes, 0);
  }
  if (edge_ban_.size() < edges) edge_ban_.resize(edges, 0);
  if (++generation_ == 0) {  // wrapped: stale stamps could read as this query's
    for (Label& l : labels_) l.stamp = 0;
    std::fill(node_ban_.begin(), node_ban_.end(), 0);
    std::fill(goal_.begin(), goal_.end(), 0);
    std::fill(edge_ban_.begin(), edge_ban_.end(), 0);
    generation_ = 1;
  }
  frontier_.Reserve(nodes);
  frontier_.Clear();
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
    goal_[g] = gen;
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
  const Eigen::Vector2d target = query.goals.empty() ? Eigen::Vector2d::Zero() : nodes[query.goals[0]].position;
  const double h_scale = astar ? graph.min_length_ratio() * query.cost_per_metre : 0.0;
  auto heuristic = [&](uint32_t n) { return astar ? h_scale * (nodes[n].position - target).norm() : 0.0; };

  Label* labels = labels_.data();
  labels[query.source] = {0, gen, kNoIndex};
  frontier_.PushOrDecrease(query.source, heuristic(query.source));
  size_t settled = 0;
  uint32_t reached = kNoIndex;
  // Each node is queued once (decrease-key) and, the heuristic being consistent, settled once:
  // what is popped is final, so nothing popped needs checking again.
  while (!frontier_.empty()) {
    const uint32_t u = frontier_.PopMin();
    const double du = labels[u].dist;
    ++settled;
    if (goal_[u] == gen) {
      reached = u;
      break;
    }
    for (const Arc* a = graph.ArcsBegin(u), *end = graph.ArcsEnd(u); a != end; ++a) {
      const uint32_t v = a->target;
      if (any_ban && (edge_ban_[a->edge] == gen || node_ban_[v] == gen)) continue;
      double w = a->length_m * query.cost_per_metre;
      if (costs && a->edge < costs->size() && (*costs)[a->edge] >= 0) w = (*costs)[a->edge];
      const double dv = du + w;
      Label& lv = labels[v];
      if (lv.stamp == gen && dv >= lv.dist) continue;
      lv = {dv, gen, a->edge};
      frontier_.PushOrDecrease(v, astar ? dv + heuristic(v) : dv);
    }
  }
  if (reached == kNoIndex) return std::nullopt;

  SearchPath path;
  path.cost = labels[reached].dist;
  path.settled = settled;
  for (uint32_t n = reached; n != query.source;) {
    const uint32_t e = labels[n].parent_edge;
    path.nodes.push_back(n);
    path.edges.push_back(e);
    path.length_m += edges[e].length_m;
    n = edges[e].a == n ? edges[e].b : edges[e].a;
  }
  path.nodes.push_back(query.source);
  std::reverse(path.nodes.begin(), path.nodes.end());
  std::reverse(path.edges.begin(), path.edges.end());
  return path;
}

}  // namespace placegraph::mapping::routing
