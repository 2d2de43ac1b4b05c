// The map queries of the soak: one client asking the daemon for a page of the map's places (or
// its status), one query at a time, as an operator's tool does, timing each round trip under load.
#ifndef PLACEGRAPH_BENCH_SOAK_QUERY_PROBE_H_
#define PLACEGRAPH_BENCH_SOAK_QUERY_PROBE_H_

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "client/client.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct QueryProbeOptions {
  std::string map_id = "soak";
  std::chrono::milliseconds pause{50};  // between one reply and the next query
  // kStatus (what `placegraph status` asks), or kListPlaces: the first page of the map's places.
  core::MapQueryKind kind = core::MapQueryKind::kStatus;
};

class QueryProbe {
 public:
  // `client` is the probe's own (queries from one thread) and outlives it.
  QueryProbe(Client* client, QueryProbeOptions options);
  ~QueryProbe();  // Stop()s

  void Start();
  void Stop();
  // Round trips in microseconds since the previous call (failed queries are counted apart).
  std::vector<double> TakeRoundTrips();
  uint64_t failures() const { return failures_; }

 private:
  void Run();

  Client* const client_;
  const QueryProbeOptions options_;
  std::mutex mutex_;
  std::vector<double> round_trips_us_;
  std::atomic<uint64_t> failures_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_SOAK_QUERY_PROBE_H_
