// The DDS half of bench/route: a 100k-place map written to a SQLite file, a real placegraphd
// (--no-mapping) serving it, and route and map_query status round trips through placegraph::Client.
#ifndef PLACEGRAPH_BENCH_ROUTE_DDS_ROUND_TRIP_H_
#define PLACEGRAPH_BENCH_ROUTE_DDS_ROUND_TRIP_H_

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bench/route/generated_graph.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct RoundTrips {
  double first_route_ms = 0;       // loads the map's route graph from the file
  std::vector<double> route_ms;    // each later route, client call to reply
  std::vector<double> floor_ms;    // map_query status round trips, interleaved with them
};

// Stores `graph` as map "bench" in `dir`/map.db, starts `daemon` on it on DDS `domain`, and times
// `queries` routes (their costs checked against `expected`, -1 where there is none), interleaved
// with as many status queries. Errors: the store's, the daemon's, a wrong route.
Result<RoundTrips> MeasureRoundTrips(const GeneratedGraph& graph, const std::vector<std::pair<uint32_t, uint32_t>>& queries,
                                     const std::vector<double>& expected, const std::string& daemon,
                                     const std::string& dir, int domain);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_ROUTE_DDS_ROUND_TRIP_H_
