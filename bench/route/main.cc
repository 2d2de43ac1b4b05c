// placegraph-bench-route: route queries on generated building grids of 10k, 100k and 1M places,
// our search (A* and Dijkstra on RouteGraph) against the Boost Graph Library's
// dijkstra_shortest_paths on the same graph and queries in the same run; then routes over DDS
// through a real placegraphd on the 100k map, against a map_query status round trip (the floor).
// Last line: one JSON object; ratio_* = ours / BGL (target <= 1.0), dds ratio = route p99 /
// (search p99 + floor p99) (target <= 2.0).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "bench/common/elapsed.h"
#include "bench/common/median.h"
#include "bench/common/served_daemon.h"
#include "bench/route/dds_round_trip.h"
#include "bench/route/generated_graph.h"
#include "client/process/child_process.h"
#include "service/mapping/routing/route_search.h"
#ifdef PLACEGRAPH_HAVE_BGL
#include "bench/route/bgl_dijkstra.h"
#endif

namespace placegraph::bench {
namespace {

using mapping::routing::SearchAlgorithm;

struct SizeFigures {
  size_t nodes = 0;
  size_t queries = 0;
  double astar_ms = 0, dijkstra_ms = 0, bgl_ms = -1;  // mean per query
  std::vector<double> astar_each_ms;
  std::vector<double> costs;  // ours, per query (-1: no route)
};

// What one query took each way, in milliseconds, and what each way found.
struct QueryTimes {
  double astar_ms = 0, dijkstra_ms = 0, bgl_ms = 0;
  double astar_cost = -1, dijkstra_cost = -1, bgl_cost = -1;  // -1: no route
};


// Runs every query A*, then Dijkstra, then (with BGL) BGL's Dijkstra, one query after another, so
// the three share whatever load the machine has while that query runs (a shared machine's load
// drifts over seconds; timing each way's queries in its own block compared different loads).
template <typename Baseline>
std::vector<QueryTimes> TimeQueries(const mapping::routing::RouteGraph& g,
                                    const std::vector<std::pair<uint32_t, uint32_t>>& queries, Baseline* baseline) {
  mapping::routing::RouteSearch search;
  std::vector<QueryTimes> out;
  for (const auto& [s, t] : queries) {
    QueryTimes q;
    mapping::routing::SearchQuery query;
    query.source = s;
    query.goals = {t};
    for (SearchAlgorithm algorithm : {SearchAlgorithm::kAStar, SearchAlgorithm::kDijkstra}) {
      query.algorithm = algorithm;
      const auto start = Clock::now();
      auto path = search.Find(g, query);
      const double ms = MsSince(start);
      (algorithm == SearchAlgorithm::kAStar ? q.astar_ms : q.dijkstra_ms) = ms;
      (algorithm == SearchAlgorithm::kAStar ? q.astar_cost : q.dijkstra_cost) = path ? path->cost : -1;
    }
    if constexpr (!std::is_void_v<Baseline>) {
      const auto start = Clock::now();
      const double d = baseline->Distance(s, t);
      q.bgl_ms = MsSince(start);
      q.bgl_cost = std::isinf(d) ? -1 : d;
    }
    out.push_back(q);
  }
  return out;
}

bool Agree(double a, double b) { return std::abs(a - b) <= 1e-6 * (1 + std::abs(b)); }

int Run(const std::vector<size_t>& sizes, size_t dds_queries, const std::string& daemon, int domain) {
  std::vector<SizeFigures> figures;
  bool bgl = false;
#ifdef PLACEGRAPH_HAVE_BGL
  bgl = true;
#else
  std::printf("Boost Graph Library missing (install libboost-graph-dev and reconfigure): no BGL baseline\n");
#endif
  GeneratedGraph dds_graph;
  std::vector<std::pair<uint32_t, uint32_t>> dds_pairs;
  std::vector<double> dds_search_ms, dds_costs;
  for (size_t n : sizes) {
    SizeFigures f;
    const GeneratedGraph generated = MakeGridGraph(n, 7);
    f.nodes = generated.positions.size();
    f.queries = n >= 1000000 ? 40 : n >= 100000 ? 200 : 1000;
    const auto queries = MakeQueries(generated, f.queries, 11);
    const mapping::routing::RouteGraph g = ToRouteGraph(generated);
    // Node index i is place i + 1 in ToRouteGraph, so the indices are the generated ones.
#ifdef PLACEGRAPH_HAVE_BGL
    BglDijkstra baseline(generated);
    const std::vector<QueryTimes> times = TimeQueries(g, queries, &baseline);
#else
    const std::vector<QueryTimes> times = TimeQueries<void>(g, queries, nullptr);
#endif
    double astar = 0, dijkstra = 0, bgl_total = 0;
    for (size_t i = 0; i < times.size(); ++i) {
      const QueryTimes& q = times[i];
      astar += q.astar_ms;
      dijkstra += q.dijkstra_ms;
      bgl_total += q.bgl_ms;
      f.astar_each_ms.push_back(q.astar_ms);
      f.costs.push_back(q.astar_cost);
      if (!Agree(q.astar_cost, q.dijkstra_cost)) {
        std::fprintf(stderr, "A* and Dijkstra disagree on query %zu: %f vs %f\n", i, q.astar_cost, q.dijkstra_cost);
        return 1;
      }
      if (bgl && !Agree(q.astar_cost, q.bgl_cost)) {
        std::fprintf(stderr, "ours and BGL disagree on query %zu: %f vs %f\n", i, q.astar_cost, q.bgl_cost);
        return 1;
      }
    }
    f.astar_ms = astar / queries.size();
    f.dijkstra_ms = dijkstra / queries.size();
    if (bgl) f.bgl_ms = bgl_total / queries.size();
    std::printf("%8zu nodes %7zu edges: A* %.3f ms, Dijkstra %.3f ms, BGL Dijkstra %s ms per query (%zu queries)\n",
                f.nodes, generated.edges.size(), f.astar_ms, f.dijkstra_ms,
                bgl ? std::to_string(f.bgl_ms).c_str() : "-", f.queries);
    if (n == 100000 && dds_queries > 0) {
      dds_graph = generated;
      dds_pairs.assign(queries.begin(), queries.begin() + std::min(dds_queries, queries.size()));
      dds_costs.assign(f.costs.begin(), f.costs.begin() + dds_pairs.size());
      dds_search_ms.assign(f.astar_each_ms.begin(), f.astar_each_ms.begin() + dds_pairs.size());
    }
    figures.push_back(std::move(f));
  }

  std::string dds_json;
  if (!dds_pairs.empty()) {
    const std::string dir = process::MakeTempDir("placegraph-bench-route");
    Result<RoundTrips> trips = MeasureRoundTrips(dds_graph, dds_pairs, dds_costs, daemon, dir, domain);
    process::RemoveTree(dir);
    if (!trips.ok()) {
      std::fprintf(stderr, "DDS round trips: %s\n", trips.status().ToString().c_str());
      return 1;
    }
    const double route_p99 = Percentile(trips->route_ms, 0.99), route_p50 = Median(trips->route_ms);
    const double floor_p99 = Percentile(trips->floor_ms, 0.99), floor_p50 = Median(trips->floor_ms);
    const double search_p99 = Percentile(dds_search_ms, 0.99), search_p50 = Median(dds_search_ms);
    const double ratio = route_p99 / (search_p99 + floor_p99);
    std::printf("DDS on the %zu-node map (%zu routes): route p50 %.3f p99 %.3f ms; search p50 %.3f p99 %.3f ms; "
                "status floor p50 %.3f p99 %.3f ms; first route (loads the graph) %.1f ms; p99 / (search + floor) %.2f\n",
                dds_graph.positions.size(), trips->route_ms.size(), route_p50, route_p99, search_p50, search_p99, floor_p50,
                floor_p99, trips->first_route_ms, ratio);
    char text[512];
    std::snprintf(text, sizeof text,
                  ", \"dds_nodes\": %zu, \"dds_routes\": %zu, \"dds_route_p50_ms\": %.3f, \"dds_route_p99_ms\": %.3f, "
                  "\"dds_search_p99_ms\": %.3f, \"dds_floor_p99_ms\": %.3f, \"dds_first_route_ms\": %.1f, "
                  "\"ratio_dds_p99_to_search_plus_floor\": %.3f",
                  dds_graph.positions.size(), trips->route_ms.size(), route_p50, route_p99, search_p99, floor_p99,
                  trips->first_route_ms, ratio);
    dds_json = text;
  }

  std::printf("{\"bench\": \"route\", \"bgl\": %s", bgl ? "true" : "false");
  for (const SizeFigures& f : figures) {
    const std::string k = f.nodes >= 999000 ? "1m" : f.nodes >= 99000 ? "100k" : "10k";
    std::printf(", \"nodes_%s\": %zu, \"astar_ms_%s\": %.4f, \"dijkstra_ms_%s\": %.4f", k.c_str(), f.nodes, k.c_str(),
                f.astar_ms, k.c_str(), f.dijkstra_ms);
    if (bgl) {
      std::printf(", \"bgl_ms_%s\": %.4f, \"ratio_%s\": %.3f, \"ratio_dijkstra_%s\": %.3f", k.c_str(), f.bgl_ms, k.c_str(),
                  f.astar_ms / f.bgl_ms, k.c_str(), f.dijkstra_ms / f.bgl_ms);
    }
  }
  std::printf("%s}\n", dds_json.c_str());
  return 0;
}

}  // namespace
}  // namespace placegraph::bench

int main(int argc, char** argv) {
  std::vector<size_t> sizes = {10000, 100000, 1000000};
  size_t dds_queries = 200;
  std::string daemon = placegraph::bench::BuiltDaemonPath();
  int domain = 77;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--max-nodes") {
      const size_t max = std::stoull(argv[i + 1]);
      std::erase_if(sizes, [max](size_t n) { return n > max; });
    } else if (flag == "--dds-queries") {
      dds_queries = std::stoull(argv[i + 1]);
    } else if (flag == "--daemon") {
      daemon = argv[i + 1];
    } else if (flag == "--domain") {
      domain = std::atoi(argv[i + 1]);
    } else {
      std::cerr << "usage: placegraph-bench-route [--max-nodes N] [--dds-queries N (0: none)] [--daemon PATH] [--domain D]\n";
      return 2;
    }
  }
  return placegraph::bench::Run(sizes, dds_queries, daemon, domain);
}
