// placegraph-bench-cli: the wall time of `placegraph status` from the command line (a new process
// each time: start, DDS discovery, the query, teardown), idle and while a fleet ingests, against
// what the same run measures of `placegraph --help` (the process start alone) and of `ddsperf`
// ping (the round trip alone). Per vendor it prints median and p90 of each; targets: median
// <= 150 ms idle and <= 300 ms under ingest. The last line is one JSON object.
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "bench/cli/ddsperf_latency.h"
#include "bench/cli/vendors.h"
#include "bench/common/elapsed.h"
#include "bench/common/flag_exit.h"
#include "bench/common/median.h"
#include "bench/common/served_daemon.h"
#include "bench/faults/robot_fleet.h"
#include "bench/ingest/vendor_name.h"
#include "client/process/child_process.h"

namespace {

using namespace placegraph;

struct WallTimes {
  double median_ms = 0;
  double p90_ms = 0;
};

struct VendorFigures {
  transport::Vendor vendor;
  WallTimes help, idle, ingesting;
  double ingest_keyframes_per_s = 0;  // acknowledged while the status calls ran
  double ddsperf_p50_us = 0;
};

// --cli, or the build's placegraph beside this benchmark's directory.
std::string CliPath(const options::Flags& flags) {
  if (!flags.GetString("cli").empty()) return flags.GetString("cli");
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return (exe.parent_path() / ".." / ".." / "client" / "cli" / "placegraph").lexically_normal().string();
}

// `runs` runs of `argv`, each timed from fork to exit; every one must exit 0.
Result<WallTimes> TimeRuns(const std::vector<std::string>& argv, int64_t runs, const std::string& log_prefix) {
  std::vector<double> ms;
  for (int64_t i = 0; i < runs; ++i) {
    const auto start = bench::Clock::now();
    process::RunResult run = process::Run(argv, log_prefix, std::chrono::seconds(30));
    ms.push_back(bench::MsSince(start));
    if (run.exit_code != 0) {
      return Unavailable(argv[1] + " exited " + std::to_string(run.exit_code) + ": " + run.err);
    }
  }
  return WallTimes{bench::Median(ms), bench::Percentile(ms, 0.9)};
}

Result<VendorFigures> MeasureVendor(transport::Vendor vendor, const options::Flags& flags, const std::string& work) {
  const int domain = static_cast<int>(flags.GetInt("domain"));
  const int64_t runs = flags.GetInt("runs");
  const std::string name = bench::VendorName(vendor);
  VendorFigures figures{vendor};
  auto help = TimeRuns({CliPath(flags), "--help"}, runs, work + "/help");
  if (!help.ok()) return help.status();
  figures.help = *help;

  const std::string daemon_path = flags.GetString("daemon").empty() ? bench::BuiltDaemonPath() : flags.GetString("daemon");
  auto daemon = bench::StartServedDaemon(daemon_path, work + "/" + name + ".sqlite", domain, vendor,
                                         {"--auto-create-maps"}, work + "/placegraphd-" + name, "bench-cli");
  if (!daemon.ok()) return daemon.status();
  const std::vector<std::string> status = {CliPath(flags), "status", "--domain", std::to_string(domain), "--dds", name,
                                           "--timeout", "10000"};
  auto idle = TimeRuns(status, runs, work + "/status-idle");
  if (!idle.ok()) return idle.status();
  figures.idle = *idle;

  bench::RobotFleetOptions fleet_options;
  fleet_options.vendor = vendor;
  fleet_options.domain_id = domain;
  fleet_options.map_id = "bench";
  fleet_options.robots = static_cast<int>(flags.GetInt("robots"));
  fleet_options.rate_hz = static_cast<double>(flags.GetInt("rate"));
  fleet_options.keyframes_per_robot = 100000;  // more than the calls take: it publishes throughout
  auto fleet = bench::RobotFleet::Create(fleet_options);
  if (!fleet.ok()) return fleet.status();
  (*fleet)->Start();
  std::this_thread::sleep_for(std::chrono::seconds(2));  // every robot matched and publishing
  const uint64_t acked_before = (*fleet)->TotalAcked();
  const auto ingest_start = bench::Clock::now();
  auto ingesting = TimeRuns(status, runs, work + "/status-ingesting");
  figures.ingest_keyframes_per_s = ((*fleet)->TotalAcked() - acked_before) / (bench::MsSince(ingest_start) / 1000);
  (*fleet)->StopPublishing();
  if (!ingesting.ok()) return ingesting.status();
  figures.ingesting = *ingesting;

  auto pings = bench::MeasureDdsperfWindows(domain + 1, work, 2);
  if (!pings.ok()) return pings.status();
  figures.ddsperf_p50_us = bench::MedianWindow(*pings).p50_us;
  return figures;
}

}  // namespace

int main(int argc, char** argv) {
  options::Flags flags;
  bench::DefineVendorFlags(flags, 108);
  flags.DefineInt("runs", 20, 1, 10000, "N", "calls of each command");
  flags.DefineInt("robots", 20, 1, 64, "N", "robots ingesting during the second series");
  flags.DefineInt("rate", 10, 1, 1000, "HZ", "keyframes (each with a detection set) per robot per second");
  flags.DefineString("cli", "", "FILE", "placegraph binary (default: the build's; another build's for a before/after)");
  flags.DefineString("daemon", "", "FILE", "placegraphd binary (default: the build's)");
  flags.DefineBool("help", "print this help");
  if (auto code = bench::ParseFlagsOrExit(flags, argc, argv, "placegraph-bench-cli")) return *code;
  auto vendors = bench::VendorsOf(flags);
  if (!vendors.ok()) {
    std::fprintf(stderr, "placegraph-bench-cli: %s\n", vendors.status().message().c_str());
    return 2;
  }
  const std::string work = process::MakeTempDir("bench-cli");
  std::string json = "{\"benchmark\": \"cli\", \"runs\": " + std::to_string(flags.GetInt("runs")) +
                     ", \"robots\": " + std::to_string(flags.GetInt("robots")) +
                     ", \"rate_hz\": " + std::to_string(flags.GetInt("rate")) + ", \"vendors\": [";
  bool first = true;
  for (transport::Vendor vendor : *vendors) {
    auto figures = MeasureVendor(vendor, flags, work);
    if (!figures.ok()) {
      std::fprintf(stderr, "placegraph-bench-cli: %s: %s\n", bench::VendorName(vendor),
                   figures.status().ToString().c_str());
      return 1;
    }
    const VendorFigures& f = *figures;
    std::printf("%s: placegraph status median %.0f ms (p90 %.0f) idle, %.0f ms (p90 %.0f) while %lld robots "
                "ingest (%.0f keyframes/s acknowledged); placegraph --help %.0f ms (p90 %.0f); status idle / "
                "--help %.2f; ddsperf ping p50 %.1f us; targets: idle <= 150 ms, ingesting <= 300 ms\n",
                bench::VendorName(vendor), f.idle.median_ms, f.idle.p90_ms, f.ingesting.median_ms,
                f.ingesting.p90_ms, static_cast<long long>(flags.GetInt("robots")), f.ingest_keyframes_per_s,
                f.help.median_ms, f.help.p90_ms, f.idle.median_ms / f.help.median_ms, f.ddsperf_p50_us);
    char entry[700];
    std::snprintf(entry, sizeof(entry),
                  "%s{\"vendor\": \"%s\", \"status_idle_median_ms\": %.1f, \"status_idle_p90_ms\": %.1f, "
                  "\"status_ingesting_median_ms\": %.1f, \"status_ingesting_p90_ms\": %.1f, "
                  "\"ingest_keyframes_per_s\": %.0f, \"help_median_ms\": %.1f, \"help_p90_ms\": %.1f, "
                  "\"idle_over_help\": %.3f, \"ddsperf_p50_us\": %.1f, \"idle_target_met\": %s, "
                  "\"ingesting_target_met\": %s}",
                  first ? "" : ", ", bench::VendorName(vendor), f.idle.median_ms, f.idle.p90_ms,
                  f.ingesting.median_ms, f.ingesting.p90_ms, f.ingest_keyframes_per_s, f.help.median_ms,
                  f.help.p90_ms, f.idle.median_ms / f.help.median_ms, f.ddsperf_p50_us,
                  f.idle.median_ms <= 150 ? "true" : "false", f.ingesting.median_ms <= 300 ? "true" : "false");
    json += entry;
    first = false;
  }
  process::RemoveTree(work);
  std::printf("%s]}\n", json.c_str());
  return 0;
}
