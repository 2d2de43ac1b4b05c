// placegraph-bench-query: `map_query` round trips (status, one at a time) from this process to a
// placegraphd holding a small fleet's map, against `ddsperf` ping/pong measured in the same run,
// in alternating rounds of one-second windows so load on the machine hits both alike. Per vendor it prints
// p50/p90/p99 of each (the median over windows) and map_query p99 / ddsperf p99 (target <= 3);
// the last line is one JSON object.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/cli/ddsperf_latency.h"
#include "bench/cli/vendors.h"
#include "bench/common/elapsed.h"
#include "bench/common/flag_exit.h"
#include "bench/common/served_daemon.h"
#include "bench/faults/robot_fleet.h"
#include "bench/ingest/vendor_name.h"
#include "client/process/child_process.h"

namespace {

using namespace placegraph;

struct VendorFigures {
  transport::Vendor vendor;
  bench::LatencyWindow map_query;
  bench::LatencyWindow ddsperf;
};

// The map the queries report on: `robots` robots' keyframes, all acknowledged.
Status FillMap(transport::Vendor vendor, int domain, int robots) {
  bench::RobotFleetOptions fleet_options;
  fleet_options.vendor = vendor;
  fleet_options.domain_id = domain;
  fleet_options.map_id = "bench";
  fleet_options.robots = robots;
  fleet_options.keyframes_per_robot = 100;
  fleet_options.rate_hz = 200;
  auto fleet = bench::RobotFleet::Create(fleet_options);
  if (!fleet.ok()) return fleet.status();
  (*fleet)->Start();
  if (!(*fleet)->WaitForAcks(std::chrono::seconds(60))) return Timeout("the fleet's keyframes were not acknowledged in 60 s");
  (*fleet)->StopPublishing();
  return Status::Ok();
}

// One second of status queries, one at a time.
Result<bench::LatencyWindow> QueryWindow(Client& client) {
  std::vector<double> micros;
  const auto end = bench::Clock::now() + std::chrono::seconds(1);
  while (bench::Clock::now() < end) {
    const auto start = bench::Clock::now();
    if (auto reply = client.GetStatus(); !reply.ok()) return reply.status();
    micros.push_back(bench::MsSince(start) * 1000);
  }
  return bench::WindowsOf(micros, micros.size()).front();
}

Result<VendorFigures> MeasureVendor(transport::Vendor vendor, const options::Flags& flags, const std::string& work) {
  const int domain = static_cast<int>(flags.GetInt("domain"));
  const std::string name = bench::VendorName(vendor);
  auto daemon = bench::StartServedDaemon(bench::BuiltDaemonPath(), work + "/" + name + ".sqlite", domain, vendor,
                                         {"--auto-create-maps"}, work + "/placegraphd-" + name, "bench-query");
  if (!daemon.ok()) return daemon.status();
  if (Status filled = FillMap(vendor, domain, static_cast<int>(flags.GetInt("robots"))); !filled.ok()) return filled;
  std::vector<bench::LatencyWindow> queries, pings;
  for (int64_t round = 0; round < flags.GetInt("rounds"); ++round) {
    // ddsperf reports once a second, so a run of 2 s gives one or two windows; as many queries.
    auto pinged = bench::MeasureDdsperfWindows(domain + 1, work, 2);
    if (!pinged.ok()) return pinged.status();
    pings.insert(pings.end(), pinged->begin(), pinged->end());
    for (size_t i = 0; i < pinged->size(); ++i) {
      auto queried = QueryWindow(*(*daemon)->client);
      if (!queried.ok()) return queried.status();
      queries.push_back(*queried);
    }
  }
  return VendorFigures{vendor, bench::MedianWindow(queries), bench::MedianWindow(pings)};
}

}  // namespace

int main(int argc, char** argv) {
  options::Flags flags;
  bench::DefineVendorFlags(flags, 108);
  flags.DefineInt("rounds", 10, 1, 1000, "N", "alternating rounds: 2 s of ddsperf, then as many 1 s windows of queries");
  flags.DefineInt("robots", 3, 1, 64, "N", "robots whose 100 keyframes each the map holds");
  flags.DefineBool("help", "print this help");
  if (auto code = bench::ParseFlagsOrExit(flags, argc, argv, "placegraph-bench-query")) return *code;
  auto vendors = bench::VendorsOf(flags);
  if (!vendors.ok()) {
    std::fprintf(stderr, "placegraph-bench-query: %s\n", vendors.status().message().c_str());
    return 2;
  }
  const std::string work = process::MakeTempDir("bench-query");
  std::vector<VendorFigures> all;
  for (transport::Vendor vendor : *vendors) {
    auto figures = MeasureVendor(vendor, flags, work);
    if (!figures.ok()) {
      std::fprintf(stderr, "placegraph-bench-query: %s: %s\n", bench::VendorName(vendor),
                   figures.status().ToString().c_str());
      return 1;
    }
    const VendorFigures& f = *figures;
    std::printf("%s: map_query (status) p50 %.1f us, p90 %.1f us, p99 %.1f us over %zu round trips; "
                "ddsperf ping p50 %.1f us, p90 %.1f us, p99 %.1f us over %zu; p99 ratio %.2f (target <= 3), "
                "p50 ratio %.2f\n",
                bench::VendorName(vendor), f.map_query.p50_us, f.map_query.p90_us, f.map_query.p99_us,
                f.map_query.count, f.ddsperf.p50_us, f.ddsperf.p90_us, f.ddsperf.p99_us, f.ddsperf.count,
                f.map_query.p99_us / f.ddsperf.p99_us, f.map_query.p50_us / f.ddsperf.p50_us);
    all.push_back(f);
  }
  process::RemoveTree(work);
  std::string json = "{\"benchmark\": \"query\", \"rounds\": " + std::to_string(flags.GetInt("rounds")) + ", \"vendors\": [";
  for (size_t i = 0; i < all.size(); ++i) {
    const VendorFigures& f = all[i];
    char entry[640];
    std::snprintf(entry, sizeof(entry),
                  "%s{\"vendor\": \"%s\", \"map_query_p50_us\": %.1f, \"map_query_p90_us\": %.1f, "
                  "\"map_query_p99_us\": %.1f, \"map_query_round_trips\": %zu, \"ddsperf_p50_us\": %.1f, "
                  "\"ddsperf_p90_us\": %.1f, \"ddsperf_p99_us\": %.1f, \"p99_ratio\": %.3f, \"p50_ratio\": %.3f}",
                  i ? ", " : "", bench::VendorName(f.vendor), f.map_query.p50_us, f.map_query.p90_us,
                  f.map_query.p99_us, f.map_query.count, f.ddsperf.p50_us, f.ddsperf.p90_us, f.ddsperf.p99_us,
                  f.map_query.p99_us / f.ddsperf.p99_us, f.map_query.p50_us / f.ddsperf.p50_us);
    json += entry;
  }
  std::printf("%s]}\n", json.c_str());
  return 0;
}
