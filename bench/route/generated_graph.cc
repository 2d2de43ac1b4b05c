#include "bench/route/generated_graph.h"

#include <cmath>
#include <random>

namespace placegraph::bench {

GeneratedGraph MakeGridGraph(size_t nodes, uint64_t seed) {
  const size_t side = static_cast<size_t>(std::ceil(std::sqrt(static_cast<double>(nodes))));
  constexpr double kSpacing = 5.0;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> detour(1.0, 1.2), jitter(-0.5, 0.5), unit(0, 1);
  GeneratedGraph g;
  g.positions.reserve(side * side);
  for (size_t r = 0; r < side; ++r) {
    for (size_t c = 0; c < side; ++c) g.positions.push_back({c * kSpacing + jitter(rng), r * kSpacing + jitter(rng)});
  }
  auto add = [&](size_t a, size_t b) {
    const double dx = g.positions[a].first - g.positions[b].first, dy = g.positions[a].second - g.positions[b].second;
    g.edges.push_back({static_cast<uint32_t>(a), static_cast<uint32_t>(b), std::hypot(dx, dy) * detour(rng)});
  };
  for (size_t r = 0; r < side; ++r) {
    for (size_t c = 0; c < side; ++c) {
      const size_t i = r * side + c;
      // Walls: 10 % of the edges are missing; the first row and column keep theirs so the grid stays connected.
      if (c + 1 < side && (r == 0 || unit(rng) > 0.1)) add(i, i + 1);
      if (r + 1 < side && (c == 0 || unit(rng) > 0.1)) add(i, i + side);
    }
  }
  return g;
}

std::vector<std::pair<uint32_t, uint32_t>> MakeQueries(const GeneratedGraph& graph, size_t count, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<uint32_t> node(0, static_cast<uint32_t>(graph.positions.size() - 1));
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (size_t i = 0; i < count; ++i) out.push_back({node(rng), node(rng)});
  return out;
}

mapping::routing::RouteGraph ToRouteGraph(const GeneratedGraph& graph) {
  mapping::routing::RouteGraph g;
  for (size_t i = 0; i < graph.positions.size(); ++i) {
    g.UpsertPlace(i + 1, {graph.positions[i].first, graph.positions[i].second}, {}, "", {});
  }
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    const GeneratedEdge& edge = graph.edges[e];
    g.UpsertEdge({e + 1, {core::NodeKind::kPlace, edge.a + 1u}, {core::NodeKind::kPlace, edge.b + 1u}, edge.length_m, false});
  }
  g.Compact();
  return g;
}

}  // namespace placegraph::bench
