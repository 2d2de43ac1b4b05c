#include "bench/route/dds_round_trip.h"

#include <chrono>
#include <cmath>

#include "bench/common/elapsed.h"
#include "bench/common/served_daemon.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::bench {
namespace {



Status StoreGraph(const GeneratedGraph& graph, const std::string& path) {
  storage::MapStoreOptions options;
  options.path = path;
  auto store = storage::CreateSqliteMapStore(options);
  if (!store.ok()) return store.status();
  if (Status s = (*store)->CreateMap("bench"); !s.ok()) return s;
  storage::PlaceGraphUpdate update;
  update.map_id = "bench";
  for (size_t i = 0; i < graph.positions.size(); ++i) {
    storage::StoredPlace p;
    p.id = i + 1;
    p.centroid = {graph.positions[i].first, graph.positions[i].second};
    p.extent.extend(p.centroid);
    update.places.push_back(p);
  }
  for (size_t e = 0; e < graph.edges.size(); ++e) {
    const GeneratedEdge& edge = graph.edges[e];
    const uint64_t a = edge.a + 1u, b = edge.b + 1u;
    update.edges.push_back({e + 1, std::min(a, b), std::max(a, b), core::EdgeKind::kTraversed, edge.length_m, 1, false});
  }
  if (Status s = (*store)->EnqueuePlaceGraphUpdate(std::move(update)); !s.ok()) return s;
  if (Status s = (*store)->Flush(); !s.ok()) return s;
  return (*store)->Close();
}

core::RouteRequest RouteOf(uint32_t from, uint32_t to) {
  core::RouteRequest r;
  r.map_id = "bench";
  r.from_id = from + 1u;
  r.to_id = to + 1u;
  return r;
}

}  // namespace

Result<RoundTrips> MeasureRoundTrips(const GeneratedGraph& graph, const std::vector<std::pair<uint32_t, uint32_t>>& queries,
                                     const std::vector<double>& expected, const std::string& daemon,
                                     const std::string& dir, int domain) {
  const std::string db = dir + "/map.db";
  if (Status s = StoreGraph(graph, db); !s.ok()) return s;
  auto served = StartServedDaemon(daemon, db, domain, transport::Vendor::kFastDds, {"--no-mapping"}, dir + "/placegraphd",
                                  "placegraph-bench-route");
  if (!served.ok()) return served.status();
  Client* client = (*served)->client.get();
  RoundTrips out;
  auto start = Clock::now();
  Result<core::RouteReply> first = client->Route(RouteOf(queries[0].first, queries[0].second));
  out.first_route_ms = MsSince(start);
  if (!first.ok()) return first.status();
  for (size_t i = 0; i < queries.size(); ++i) {
    start = Clock::now();
    Result<core::RouteReply> reply = client->Route(RouteOf(queries[i].first, queries[i].second));
    out.route_ms.push_back(MsSince(start));
    if (!reply.ok()) return reply.status();
    if (!reply->status.ok()) return reply->status;
    if (expected[i] >= 0 && std::abs(reply->cost - expected[i]) > 1e-6 * (1 + expected[i])) {
      return Internal("route " + std::to_string(i) + " costs " + std::to_string(reply->cost) + ", expected " +
                      std::to_string(expected[i]));
    }
    start = Clock::now();
    Result<core::MapQueryReply> status = client->GetStatus();
    out.floor_ms.push_back(MsSince(start));
    if (!status.ok()) return status.status();
  }
  return out;
}

}  // namespace placegraph::bench
