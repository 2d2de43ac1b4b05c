// placegraph-bench-soak: a real placegraphd and a fleet of simulated robots (in-process Client
// participants) patrolling a building at a robot's rate for minutes; every minute it prints the
// ingest rate, the map_query round trip p50/p99 under that load and the daemon's resident memory
// (/proc), and it ends with one JSON line holding the figures and the memory change over the
// last 5 minutes (target: flat within 10 %).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bench/common/flag_exit.h"
#include "bench/common/median.h"
#include "bench/common/process_memory.h"
#include "bench/common/served_daemon.h"
#include "bench/soak/patrol_fleet.h"
#include "bench/soak/query_probe.h"

namespace {

using namespace placegraph;
using Clock = std::chrono::steady_clock;

constexpr double kFlatTarget = 0.10;  // the daemon's RSS over the last window, ±10 %

struct MemorySample {
  double at_s = 0;
  double rss_mib = 0;
};

struct Percentiles {
  double p50_us = 0, p99_us = 0;
  size_t count = 0;
};

Percentiles Of(const std::vector<double>& us) {
  if (us.empty()) return {};
  return {bench::Percentile(us, 0.5), bench::Percentile(us, 0.99), us.size()};
}

// The sample taken nearest `at_s`.
double RssAt(const std::vector<MemorySample>& samples, double at_s) {
  double best = samples.front().rss_mib, distance = 1e300;
  for (const MemorySample& s : samples) {
    if (std::abs(s.at_s - at_s) < distance) distance = std::abs(s.at_s - at_s), best = s.rss_mib;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  options::Flags flags;
  flags.DefineInt("minutes", 10, 1, 1440, "N", "how long the fleet patrols");
  flags.DefineInt("robots", 32, 1, 256, "N", "robots, one DDS participant each");
  flags.DefineInt("rate", 10, 1, 100, "HZ", "keyframes (each with its detections and scan) per second per robot");
  flags.DefineInt("rows", 8, 1, 1000, "N", "rows of 6 m rooms in the building");
  flags.DefineInt("rooms-per-row", 25, 1, 1000, "N", "rooms in each row");
  flags.DefineChoice("dds", "fastdds", {"fastdds", "cyclonedds"}, "the DDS vendor of the daemon and the robots");
  flags.DefineChoice("query", "status", {"status", "places"}, "the map_query timed: status, or the first page of places");
  flags.DefineInt("domain", 112, 0, 232, "N", "DDS domain id");
  flags.DefineInt("memory-period", 10, 1, 600, "S", "seconds between readings of the daemon's memory");
  flags.DefineString("work-dir", "", "DIR", "database and daemon log (default: a fresh directory under /tmp)");
  flags.DefineString("daemon", "", "PATH", "placegraphd to run, e.g. a wrapper under a heap profiler (default: the build's)");
  flags.DefineBool("help", "print this help");
  if (auto code = bench::ParseFlagsOrExit(flags, argc, argv, "placegraph-bench-soak")) return *code;
  const int minutes = static_cast<int>(flags.GetInt("minutes"));
  const auto vendor = flags.GetString("dds") == "cyclonedds" ? transport::Vendor::kCycloneDds : transport::Vendor::kFastDds;
  const int domain = static_cast<int>(flags.GetInt("domain"));
  std::string work_dir = flags.GetString("work-dir");
  if (work_dir.empty()) work_dir = "/tmp/placegraph-bench-soak-" + std::to_string(getpid());
  std::filesystem::create_directories(work_dir);
  std::filesystem::remove(work_dir + "/soak.db");

  bench::PatrolFleetOptions fleet_options;
  fleet_options.vendor = vendor;
  fleet_options.domain_id = domain;
  fleet_options.robots = static_cast<int>(flags.GetInt("robots"));
  fleet_options.rate_hz = static_cast<double>(flags.GetInt("rate"));
  fleet_options.rows = static_cast<int>(flags.GetInt("rows"));
  fleet_options.rooms_per_row = static_cast<int>(flags.GetInt("rooms-per-row"));
  const double offered = fleet_options.robots * fleet_options.rate_hz;
  std::printf("soak benchmark: %s, %d robots at %.0f Hz (%.0f keyframes/s offered, each with detections and a scan), "
              "%d rows x %d rooms, %d minutes\n",
              flags.GetString("dds").c_str(), fleet_options.robots, fleet_options.rate_hz, offered, fleet_options.rows,
              fleet_options.rooms_per_row, minutes);

  const std::string daemon_path = flags.GetString("daemon").empty() ? bench::BuiltDaemonPath() : flags.GetString("daemon");
  auto daemon = bench::StartServedDaemon(daemon_path, work_dir + "/soak.db", domain, vendor, {},
                                         work_dir + "/placegraphd", "soak-cli");
  if (!daemon.ok()) {
    std::fprintf(stderr, "placegraphd: %s\n", daemon.status().ToString().c_str());
    return 1;
  }
  Client& cli = *(*daemon)->client;
  const int pid = static_cast<int>((*daemon)->process->pid());
  if (auto created = cli.CreateMap(fleet_options.map_id); !created.ok()) {
    std::fprintf(stderr, "map create: %s\n", created.status().ToString().c_str());
    return 1;
  }
  ClientOptions probe_options;
  probe_options.vendor = vendor;
  probe_options.domain_id = domain;
  probe_options.require_loopback = true;
  probe_options.participant_name = "soak-probe";
  auto probe_client = Client::Create(probe_options);
  if (!probe_client.ok()) {
    std::fprintf(stderr, "probe: %s\n", probe_client.status().ToString().c_str());
    return 1;
  }
  auto fleet = bench::PatrolFleet::Create(fleet_options);
  if (!fleet.ok()) {
    std::fprintf(stderr, "fleet: %s\n", fleet.status().ToString().c_str());
    return 1;
  }
  if (Status s = (*fleet)->WaitForDaemon(std::chrono::seconds(60)); !s.ok()) {
    std::fprintf(stderr, "fleet: %s\n", s.ToString().c_str());
    return 1;
  }
  bench::QueryProbeOptions query;
  query.map_id = fleet_options.map_id;
  query.kind = flags.GetString("query") == "status" ? core::MapQueryKind::kStatus : core::MapQueryKind::kListPlaces;
  bench::QueryProbe probe(probe_client->get(), query);
  // The first query waits for discovery; it is not a round trip of interest.
  (void)(*probe_client)->ListPlaces(fleet_options.map_id);

  const double rss_idle = bench::ReadResidentMemoryOf(pid).now_mib;
  std::vector<MemorySample> memory{{0.0, rss_idle}};
  std::vector<double> all_round_trips;
  const auto start = Clock::now();
  (*fleet)->Start();
  probe.Start();
  const auto period = std::chrono::seconds(flags.GetInt("memory-period"));
  uint64_t acked_before = 0;
  double last_rate = 0;
  for (int minute = 1; minute <= minutes; ++minute) {
    const auto minute_end = start + std::chrono::minutes(minute);
    for (auto next = Clock::now() + period; next < minute_end; next += period) {
      std::this_thread::sleep_until(next);
      memory.push_back({std::chrono::duration<double>(Clock::now() - start).count(), bench::ReadResidentMemoryOf(pid).now_mib});
    }
    std::this_thread::sleep_until(minute_end);
    const double at_s = std::chrono::duration<double>(Clock::now() - start).count();
    const double rss = bench::ReadResidentMemoryOf(pid).now_mib;
    memory.push_back({at_s, rss});
    const uint64_t acked = (*fleet)->KeyframesAcked();
    last_rate = static_cast<double>(acked - acked_before) / 60.0;
    acked_before = acked;
    const std::vector<double> round_trips = probe.TakeRoundTrips();
    all_round_trips.insert(all_round_trips.end(), round_trips.begin(), round_trips.end());
    const Percentiles q = Of(round_trips);
    auto status = cli.GetStatus();
    const std::string queues = status.ok() ? "mapping queue " + std::to_string(status->mapping_queue) +
                                                 ", waiting samples " + std::to_string(status->pending_samples)
                                           : "status: " + status.status().ToString();
    std::printf("  minute %2d: ingest %7.1f keyframes/s (%.2f of offered), map_query p50 %8.0f us p99 %8.0f us (%zu), "
                "daemon RSS %7.1f MiB, %s, rejects %llu\n",
                minute, last_rate, last_rate / offered, q.p50_us, q.p99_us, q.count, rss, queues.c_str(),
                static_cast<unsigned long long>((*fleet)->Rejects()));
    std::fflush(stdout);
    if (!(*daemon)->process->Running()) {
      std::fprintf(stderr, "placegraphd exited: %s\n", (*daemon)->process->Stderr().c_str());
      return 1;
    }
  }
  probe.Stop();
  (*fleet)->Stop();
  const uint64_t sent = (*fleet)->KeyframesSent();
  // What was sent is acknowledged a little later; the figure says how much of it came.
  const auto drain_deadline = Clock::now() + std::chrono::seconds(60);
  while ((*fleet)->KeyframesAcked() < sent && Clock::now() < drain_deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const uint64_t acked = (*fleet)->KeyframesAcked();
  const double end_s = memory.back().at_s;
  // The last 5 minutes, or the second half of a shorter run.
  const double window_s = std::min(300.0, end_s / 2);
  const double rss_window_start = RssAt(memory, end_s - window_s), rss_end = memory.back().rss_mib;
  const double change = rss_end / rss_window_start - 1.0;
  const Percentiles q = Of(all_round_trips);
  const bool flat = std::abs(change) <= kFlatTarget;
  std::printf("  sent %llu keyframes, %llu acknowledged; %llu rejects, %llu writes retried, %llu queries failed\n",
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(acked),
              static_cast<unsigned long long>((*fleet)->Rejects()), static_cast<unsigned long long>((*fleet)->WriteRetries()),
              static_cast<unsigned long long>(probe.failures()));
  std::printf("  rejects by reason: %s\n", (*fleet)->RejectSummary().c_str());
  std::printf("  daemon RSS idle %.1f MiB, %.1f MiB %.0f s before the end, %.1f MiB at the end: change %+.3f "
              "(target within +-%.2f)\n",
              rss_idle, rss_window_start, window_s, rss_end, change, kFlatTarget);
  std::printf("{\"benchmark\":\"soak\",\"dds\":\"%s\",\"query\":\"%s\",\"robots\":%d,\"rate_hz\":%.0f,\"minutes\":%d,"
              "\"offered_keyframes_per_s\":%.1f,\"last_minute_keyframes_per_s\":%.1f,\"keyframes_sent\":%llu,"
              "\"keyframes_acked\":%llu,\"rejects\":%llu,\"map_query_p50_us\":%.0f,\"map_query_p99_us\":%.0f,"
              "\"map_queries\":%zu,\"map_query_failures\":%llu,\"rss_idle_mib\":%.1f,\"rss_window_start_mib\":%.1f,"
              "\"rss_end_mib\":%.1f,\"rss_window_s\":%.0f,\"rss_change_ratio\":%.4f,\"target_rss_change\":%.2f,"
              "\"rss_flat\":%s}\n",
              flags.GetString("dds").c_str(), flags.GetString("query").c_str(), fleet_options.robots, fleet_options.rate_hz,
              minutes, offered, last_rate,
              static_cast<unsigned long long>(sent), static_cast<unsigned long long>(acked),
              static_cast<unsigned long long>((*fleet)->Rejects()), q.p50_us, q.p99_us, q.count,
              static_cast<unsigned long long>(probe.failures()), rss_idle, rss_window_start, rss_end, window_s, change,
              kFlatTarget, flat ? "true" : "false");
  // Figures of a fleet whose keyframes were lost, or with no query answered, measure nothing.
  if (acked < sent || q.count == 0) {
    std::fprintf(stderr, "soak: %s\n", acked < sent ? "keyframes sent were not all acknowledged" : "no map query answered");
    return 3;
  }
  return 0;
}
