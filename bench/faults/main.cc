// placegraph-bench-faults: placegraphd and a fleet of robots (placegraph::Client participants) in
// a private network namespace of their own, under faults: 10 % and 30 % UDP loss, the link cut,
// placegraphd killed -9 and restarted again and again, and a robot's backlog built while the
// daemon was down. Per DDS vendor (both unless --dds names one) it prints keyframes sent,
// acknowledged and stored (read from the SQLite file, each exactly once), the ingest rate, restart
// to first ack, the daemon's RSS over time and integrity_check after every restart, as ratios
// against a no-fault baseline of the same run; the last line is one JSON object. Exit 1 when an
// acknowledged keyframe is lost, one is stored twice, integrity_check fails or a keyframe stays
// unacknowledged; 77 without root (no namespace). --ci runs the short form the test suite runs.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "bench/common/flag_exit.h"
#include "bench/common/served_daemon.h"
#include "bench/faults/fault_report.h"
#include "bench/faults/private_network.h"
#include "bench/faults/scenario.h"
#include "service/options/flags.h"

namespace {

using namespace placegraph;

constexpr int kSkip = 77;  // ctest's SKIP_RETURN_CODE

void DefineFlags(options::Flags& flags) {
  flags.DefineString("dds", "", "fastdds|cyclonedds", "run only this DDS vendor (default: both)");
  flags.DefineString("scenarios", "baseline,loss10,loss30,cut,kill,backlog", "LIST",
                     "which scenarios, comma-separated");
  flags.DefineInt("robots", 20, 1, 30, "N", "robots ingesting at once");
  flags.DefineInt("rate", 5, 1, 100, "HZ", "keyframes per second per robot");
  flags.DefineInt("loss-s", 30, 1, 3600, "S", "how long each loss phase lasts");
  flags.DefineInt("cut-s", 30, 1, 3600, "S", "how long the link is down");
  flags.DefineInt("kill-period-s", 20, 1, 3600, "S", "placegraphd's life between kills");
  flags.DefineInt("kill-s", 180, 1, 36000, "S", "how long the kill series lasts");
  flags.DefineInt("backlog", 10000, 1, 1000000, "N", "keyframes the backlog robot sends while the daemon is down");
  flags.DefineInt("down-s", 120, 1, 3600, "S", "how long the daemon is down for the backlog");
  flags.DefineInt("backlog-robots", 1, 1, 30, "N", "robots building a backlog each while the daemon is down");
  flags.DefineInt("drain-s", 120, 1, 3600, "S", "the longest wait for the last acks (and a backlog's catch-up)");
  flags.DefineInt("domain", 230, 0, 232, "N", "DDS domain (inside the private namespace)");
  flags.DefineString("work-dir", "", "DIR", "where databases and logs go (default: a temp dir)");
  flags.DefineString("daemon", "", "FILE", "placegraphd binary (default: the build's)");
  flags.DefineBool("ci", "the short form: 5 robots, 30 % loss for 10 s, two kill -9 restarts 3 s apart");
  flags.DefineBool("help", "print this help");
}

std::vector<bench::ScenarioOptions> Scenarios(const options::Flags& flags) {
  const bool ci = flags.GetBool("ci");
  bench::ScenarioOptions base;
  base.robots = ci ? 5 : static_cast<int>(flags.GetInt("robots"));
  base.rate_hz = static_cast<double>(flags.GetInt("rate"));
  base.warmup_s = ci ? 2 : 5;
  base.after_s = ci ? 1 : 5;
  base.drain_s = ci ? 30 : static_cast<double>(flags.GetInt("drain-s"));
  std::vector<bench::ScenarioOptions> all;
  auto add = [&](std::string name, bench::Fault fault, double fault_s) {
    bench::ScenarioOptions o = base;
    o.name = std::move(name);
    o.fault = fault;
    o.fault_s = fault_s;
    all.push_back(o);
    return &all.back();
  };
  add("baseline", bench::Fault::kNone, static_cast<double>(flags.GetInt("loss-s")));
  add("loss10", bench::Fault::kUdpLoss, static_cast<double>(flags.GetInt("loss-s")))->loss_percent = 10;
  add("loss30", bench::Fault::kUdpLoss, ci ? 10 : static_cast<double>(flags.GetInt("loss-s")))->loss_percent = 30;
  bench::ScenarioOptions* cut = add("cut", bench::Fault::kLinkCut, static_cast<double>(flags.GetInt("cut-s")));
  cut->warmup_s = cut->after_s = 10;
  bench::ScenarioOptions* kill = add("kill", bench::Fault::kKillRestart, ci ? 6 : static_cast<double>(flags.GetInt("kill-s")));
  kill->kill_period_s = ci ? 3 : static_cast<double>(flags.GetInt("kill-period-s"));
  bench::ScenarioOptions* backlog = add("backlog", bench::Fault::kDaemonDown, static_cast<double>(flags.GetInt("down-s")));
  backlog->robots = static_cast<int>(flags.GetInt("backlog-robots"));
  backlog->rate_hz = static_cast<double>(flags.GetInt("backlog")) / backlog->fault_s;
  backlog->warmup_s = 3;
  backlog->after_s = 0;

  std::vector<std::string> wanted;
  std::stringstream list(ci ? std::string("loss30,kill") : flags.GetString("scenarios"));
  for (std::string name; std::getline(list, name, ',');) wanted.push_back(name);
  std::vector<bench::ScenarioOptions> chosen;
  for (const std::string& name : wanted) {
    for (const auto& o : all) {
      if (o.name == name) chosen.push_back(o);
    }
  }
  return chosen;
}

// The loopback profiles of the source tree, unless the environment names others.
void UseLoopbackProfiles() {
  const std::string dds = std::string(PLACEGRAPH_SOURCE_DIR) + "/deploy/dds/";
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", (dds + "fastdds_loopback.xml").c_str(), 0);
  setenv("CYCLONEDDS_URI", ("file://" + dds + "cyclonedds_loopback.xml").c_str(), 0);
  unsetenv("ROS_DISCOVERY_SERVER");
}

}  // namespace

int main(int argc, char** argv) {
  options::Flags flags;
  DefineFlags(flags);
  if (auto code = bench::ParseFlagsOrExit(flags, argc, argv, "placegraph-bench-faults")) return *code;
  std::vector<transport::Vendor> vendors = {transport::Vendor::kFastDds, transport::Vendor::kCycloneDds};
  if (!flags.GetString("dds").empty()) {
    auto vendor = transport::ParseVendor(flags.GetString("dds"));
    if (!vendor.ok()) {
      std::fprintf(stderr, "%s\n", vendor.status().message().c_str());
      return 2;
    }
    vendors = {*vendor};
  }
  const std::vector<bench::ScenarioOptions> scenarios = Scenarios(flags);
  if (scenarios.empty()) {
    std::fprintf(stderr, "--scenarios names none of baseline,loss10,loss30,cut,kill,backlog\n");
    return 2;
  }
  std::string work = flags.GetString("work-dir");
  if (work.empty()) {
    std::string pattern = (std::filesystem::temp_directory_path() / "placegraph-faults-XXXXXX").string();
    work = mkdtemp(pattern.data());
  }
  std::filesystem::create_directories(work);
  UseLoopbackProfiles();
  auto network = bench::PrivateNetwork::Enter(work);
  if (!network.ok()) {
    std::printf("SKIPPED: %s\n", network.status().ToString().c_str());
    return network.status().code() == ErrorCode::kFailedPrecondition ? kSkip : 1;
  }
  std::printf("fault benchmark: placegraphd and its robots in a private network namespace (lo only), work dir %s\n",
              work.c_str());
  std::fflush(stdout);

  bench::ScenarioSetup setup;
  setup.daemon_path = flags.GetString("daemon").empty() ? bench::BuiltDaemonPath() : flags.GetString("daemon");
  setup.domain = static_cast<int>(flags.GetInt("domain"));
  setup.network = &*network;
  bool passed = true;
  std::string json;
  for (transport::Vendor vendor : vendors) {
    const char* name = vendor == transport::Vendor::kFastDds ? "fastdds" : "cyclonedds";
    setup.vendor = vendor;
    setup.work_dir = work + "/" + name;
    std::printf("%s:\n", name);
    std::vector<bench::ScenarioResult> results;
    results.reserve(scenarios.size());  // `baseline` points into it
    const bench::ScenarioResult* baseline = nullptr;
    std::string scenarios_json;
    for (const bench::ScenarioOptions& o : scenarios) {
      auto result = bench::RunScenario(o, setup);
      if (!result.ok()) {
        std::printf("  %s: could not run: %s\n", o.name.c_str(), result.status().ToString().c_str());
        passed = false;
        continue;
      }
      results.push_back(std::move(result).value());
      if (o.fault == bench::Fault::kNone) baseline = &results.back();
      std::printf("%s", bench::FormatScenario(results.back(), baseline).c_str());
      std::fflush(stdout);
      scenarios_json += (scenarios_json.empty() ? "" : ",") + bench::ScenarioJson(results.back(), baseline);
      passed = passed && results.back().Passed();
    }
    json += std::string(json.empty() ? "" : ",") + "\"" + name + "\":[" + scenarios_json + "]";
  }
  std::printf("{\"benchmark\":\"faults\",\"passed\":%s,\"vendors\":{%s}}\n", passed ? "true" : "false", json.c_str());
  return passed ? 0 : 1;
}
