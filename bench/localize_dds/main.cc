// placegraph-bench-localize-dds: localize round trips over DDS through a real placegraphd on a
// 1,000-junction map (a corridor grid imported as its prior layer), for each vendor, next to the
// DDS round-trip floor measured in the same run: the same request with a NaN length, which the
// daemon refuses before any search, so its round trip is the transport's and the map lookup's only.
// Last line: one JSON object; ratio_p99_to_floor_<vendor> = localize p99 / floor p99 (target <= 2).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "bench/common/elapsed.h"
#include "bench/common/median.h"
#include "bench/common/served_daemon.h"
#include "client/process/child_process.h"
#include "client/sim/prior_corridor_grid.h"

namespace placegraph::bench {
namespace {



struct VendorFigures {
  std::vector<double> localize_ms, floor_ms;
  // Queries whose best path is the walk driven. A one-corridor walk between two junctions of one
  // type fits both directions equally (a prior layer has no objects), so this stays below 1.
  size_t top1 = 0;
};

Result<VendorFigures> Measure(transport::Vendor vendor, const core::ImportPriorRequest& grid, size_t queries, int domain,
                              const std::string& daemon, const std::string& dir) {
  const std::string name = vendor == transport::Vendor::kCycloneDds ? "cyclonedds" : "fastdds";
  auto served = StartServedDaemon(daemon, dir + "/" + name + ".db", domain, vendor, {"--no-mapping"},
                                  dir + "/placegraphd-" + name, "placegraph-bench-localize-dds");
  if (!served.ok()) return served.status();
  Client& client = *(*served)->client;
  Result<core::ImportPriorReply> imported = client.ImportPrior(grid);
  if (!imported.ok()) return imported.status();
  if (!imported->status.ok()) return imported->status;
  // The first query builds the map's LocalizationMap; it is not a round trip of interest.
  const std::vector<size_t> first = sim::RandomWalk(grid, 2, 0);
  if (Result<core::LocalizeReply> r = client.Localize(sim::ObserveWalk(grid, first)); !r.ok()) return r.status();
  VendorFigures figures;
  for (size_t q = 0; q < queries; ++q) {
    const std::vector<size_t> walk = sim::RandomWalk(grid, 1 + static_cast<int>(q % 4), q + 1);
    core::LocalizeRequest request = sim::ObserveWalk(grid, walk);
    request.max_hypotheses = 5;
    auto start = Clock::now();
    Result<core::LocalizeReply> reply = client.Localize(request);
    figures.localize_ms.push_back(MsSince(start));
    if (!reply.ok()) return reply.status();
    if (!reply->status.ok()) return reply->status;
    std::vector<uint64_t> truth;
    for (size_t index : walk) truth.push_back(sim::PriorJunctionId(index));
    if (!reply->hypotheses.empty() && reply->hypotheses[0].junction_ids == truth) ++figures.top1;
    request.steps.back().travelled_m = std::numeric_limits<float>::quiet_NaN();
    start = Clock::now();
    Result<core::LocalizeReply> refused = client.Localize(request);
    figures.floor_ms.push_back(MsSince(start));
    if (!refused.ok()) return refused.status();
    if (refused->error != core::LocalizeError::kBadValue) {
      return Internal("the floor query was not refused as BAD_VALUE: " + refused->status.ToString());
    }
  }
  return figures;
}

}  // namespace
}  // namespace placegraph::bench

int main(int argc, char** argv) {
  using namespace placegraph;
  int columns = 40, rows = 25;  // 1,000 junctions
  size_t queries = 200;
  int domain = 182;
  std::vector<std::string> vendors = {"fastdds", "cyclonedds"};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--queries") {
      queries = std::stoul(value);
    } else if (flag == "--domain") {
      domain = std::stoi(value);
    } else if (flag == "--dds") {
      vendors = {value};
    } else if (flag == "--columns") {
      columns = std::stoi(value);
    } else if (flag == "--rows") {
      rows = std::stoi(value);
    } else {
      std::fprintf(stderr, "usage: placegraph-bench-localize-dds [--queries N] [--domain D] [--dds fastdds|cyclonedds] "
                           "[--columns C] [--rows R]\n");
      return 2;
    }
  }
  const core::ImportPriorRequest grid = sim::MakePriorCorridorGrid("bench", {.columns = columns, .rows = rows, .seed = 1});
  const std::string dir = process::MakeTempDir("placegraph-bench-localize-dds");
  std::string json = "{\"benchmark\": \"localize_dds\", \"junctions\": " + std::to_string(grid.junctions.size()) +
                     ", \"corridors\": " + std::to_string(grid.corridors.size()) + ", \"queries\": " + std::to_string(queries);
  int exit_code = 0;
  for (const std::string& vendor : vendors) {
    const auto v = vendor == "cyclonedds" ? transport::Vendor::kCycloneDds : transport::Vendor::kFastDds;
    Result<bench::VendorFigures> f = bench::Measure(v, grid, queries, domain, bench::BuiltDaemonPath(), dir);
    if (!f.ok()) {
      std::fprintf(stderr, "%s: %s\n", vendor.c_str(), f.status().ToString().c_str());
      exit_code = 1;
      continue;
    }
    const double p50 = bench::Median(f->localize_ms), p99 = bench::Percentile(f->localize_ms, 0.99);
    const double floor_p50 = bench::Median(f->floor_ms), floor_p99 = bench::Percentile(f->floor_ms, 0.99);
    const double top1 = static_cast<double>(f->top1) / static_cast<double>(queries);
    std::printf("%s, %zu junctions, %zu queries (walks of 1-4 corridors): localize p50 %.3f p99 %.3f ms; "
                "floor (same request refused before the search) p50 %.3f p99 %.3f ms; p99 / floor p99 %.2f "
                "(target <= 2); top-1 %.3f\n",
                vendor.c_str(), grid.junctions.size(), queries, p50, p99, floor_p50, floor_p99, p99 / floor_p99, top1);
    char figures[512];
    std::snprintf(figures, sizeof figures,
                  ", \"p50_ms_%s\": %.3f, \"p99_ms_%s\": %.3f, \"floor_p50_ms_%s\": %.3f, \"floor_p99_ms_%s\": %.3f, "
                  "\"ratio_p99_to_floor_%s\": %.3f, \"top1_%s\": %.3f",
                  vendor.c_str(), p50, vendor.c_str(), p99, vendor.c_str(), floor_p50, vendor.c_str(), floor_p99,
                  vendor.c_str(), p99 / floor_p99, vendor.c_str(), top1);
    json += figures;
  }
  std::printf("%s}\n", json.c_str());
  std::filesystem::remove_all(dir);
  return exit_code;
}
