// Shortest routes on a RouteGraph: Dijkstra (bidirectional: from the source and from the goals)
// to the nearest of a set of goals, A* (Euclidean heuristic) to one. The route handler keeps one
// per map beside its graph; not thread-safe.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_SEARCH_H_
#define PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_SEARCH_H_

#include <cstdint>
#include <limits>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "service/mapping/routing/frontier_heap.h"
#include "service/mapping/routing/route_graph.h"

namespace placegraph::mapping::routing {

enum class SearchAlgorithm : uint8_t { kDijkstra = 0, kAStar };

// One query, in node and edge indices of the graph it runs on.
struct SearchQuery {
  uint32_t source = kNoIndex;
  std::vector<uint32_t> goals;  // the route ends at the cheapest of them
  SearchAlgorithm algorithm = SearchAlgorithm::kAStar;  // A* with one goal; Dijkstra with several
  double cost_per_metre = 1.0;   // length: 1; time: 1 / nominal speed (s per m)
  bool avoid_blocked = true;     // blocked edges are not used
  std::vector<uint32_t> avoid_nodes;  // never entered (the source and goals excepted)
  std::vector<uint32_t> avoid_edges;  // edge indices never used
  const std::set<uint64_t>* restricted = nullptr;  // edge ids the robot may not use; null: none
  // Per edge index, what using the edge costs (e.g. its learned traversal time); an entry < 0,
  // or an index past the end, costs length_m * cost_per_metre. Null: every edge does. With
  // costs given the search is Dijkstra (no Euclidean bound holds for learned costs).
  const std::vector<double>* edge_costs = nullptr;
};

struct SearchPath {
  std::vector<uint32_t> nodes;  // source first, goal last
  std::vector<uint32_t> edges;  // edges[i] joins nodes[i] and nodes[i + 1]
  double cost = 0;
  double length_m = 0;
  size_t settled = 0;  // nodes taken off the queue (work done)
};

class RouteSearch {
 public:
  // The cheapest path, or nullopt when no goal is reachable under the query's bans. Indices
  // must be of `graph` (asserted). Scratch space is kept between calls and grows with the graph:
  // a query costs what it explores, not the graph's size.
  std::optional<SearchPath> Find(const RouteGraph& graph, const SearchQuery& query);

 private:
  void Prepare(size_t nodes, size_t edges);
  // Where the two searches of a bidirectional Dijkstra met at the least cost found so far.
  struct Meeting {
    uint32_t node = kNoIndex;
    double cost = std::numeric_limits<double>::infinity();
  };
  // A* to the one goal: the goal, or kNoIndex. kBans: the query bans nodes or edges.
  template <bool kBans>
  uint32_t AStar(const RouteGraph& graph, const SearchQuery& query, size_t& settled);
  // Dijkstra from the source and, at once, from every goal, each side settling what is nearer
  // its end (on a floor about half the nodes one search from the source settles).
  std::optional<SearchPath> BothWays(const RouteGraph& graph, const SearchQuery& query, bool any_ban);
  template <bool kBans, bool kCosts>
  Meeting RunBothWays(const RouteGraph& graph, const SearchQuery& query, size_t& settled);
  // Settles the nearest node of side kSide (0: from the source, 1: from the goals) and relaxes
  // its arcs; `other_top` is the other side's nearest key (a bound on what it has not settled).
  template <int kSide, bool kBans, bool kCosts>
  void SettleNext(const RouteGraph& graph, const SearchQuery& query, double other_top, Meeting& best);
  // The forward labels' path from `source` to `to`, appended to `path` (empty) in order.
  void AppendForward(const RouteGraph& graph, uint32_t source, uint32_t to, SearchPath& path) const;

  // What the search knows of a node, packed so a relaxation reads one 16-byte slot.
  struct Label {
    double dist = 0;
    uint32_t stamp = 0;  // == generation_: dist and parent_edge are this query's
    uint32_t parent_edge = kNoIndex;
  };

  uint32_t generation_ = 0;
  // Both searches' labels of a node in one 32-byte slot ([0] from the source, [1] from the
  // goals), so the check for a meeting reads what the relaxation already loaded.
  struct TwoWayLabel {
    double dist[2];
    uint32_t stamp[2] = {0, 0};
    uint32_t parent[2];
    void Set(int side, double d, uint32_t gen, uint32_t edge) {
      dist[side] = d;
      stamp[side] = gen;
      parent[side] = edge;
    }
  };

  std::vector<Label> labels_;  // A*
  std::vector<TwoWayLabel> two_way_;  // Dijkstra
  std::vector<uint32_t> node_ban_;  // == generation_: avoided
  std::vector<uint32_t> edge_ban_;  // == generation_: not to be used
  FrontierHeap frontier_, back_frontier_;
};

}  // namespace placegraph::mapping::routing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_SEARCH_H_
