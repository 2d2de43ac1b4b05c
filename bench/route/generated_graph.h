// The graphs bench/route searches: a building-like grid of places (5 m apart, 4-neighbour edges,
// walked lengths 0-20 % over the straight line, 10 % of edges walled off), and its queries.
#ifndef PLACEGRAPH_BENCH_ROUTE_GENERATED_GRAPH_H_
#define PLACEGRAPH_BENCH_ROUTE_GENERATED_GRAPH_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "service/mapping/routing/route_graph.h"

namespace placegraph::bench {

struct GeneratedEdge {
  uint32_t a = 0, b = 0;  // node indices (place id = index + 1)
  double length_m = 0;
};

struct GeneratedGraph {
  std::vector<std::pair<double, double>> positions;  // by node index
  std::vector<GeneratedEdge> edges;
};

// About `nodes` places (the nearest square grid); the same for the same seed.
GeneratedGraph MakeGridGraph(size_t nodes, uint64_t seed);

// `count` (source, target) node-index pairs, drawn with `seed`.
std::vector<std::pair<uint32_t, uint32_t>> MakeQueries(const GeneratedGraph& graph, size_t count, uint64_t seed);

// The graph as the route handler holds it: place ids index + 1, edge ids index + 1.
mapping::routing::RouteGraph ToRouteGraph(const GeneratedGraph& graph);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_ROUTE_GENERATED_GRAPH_H_
