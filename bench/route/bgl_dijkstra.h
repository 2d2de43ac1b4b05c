// The Boost Graph Library baseline of bench/route: the same graph in BGL's compressed sparse row
// graph, searched by dijkstra_shortest_paths stopped at the target (its documented visitor idiom).
#ifndef PLACEGRAPH_BENCH_ROUTE_BGL_DIJKSTRA_H_
#define PLACEGRAPH_BENCH_ROUTE_BGL_DIJKSTRA_H_

#include <cstdint>
#include <memory>

#include "bench/route/generated_graph.h"

namespace placegraph::bench {

class BglDijkstra {
 public:
  explicit BglDijkstra(const GeneratedGraph& graph);
  ~BglDijkstra();
  // The shortest distance from `source` to `target` (infinity when unreachable).
  double Distance(uint32_t source, uint32_t target);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_ROUTE_BGL_DIJKSTRA_H_
