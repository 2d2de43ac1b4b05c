// One fault scenario of placegraph-bench-faults: a fresh placegraphd and database, a fleet
// publishing at a fixed rate, one fault (none for the baseline) in the middle, then the wait for
// the last acks and the file read back. Each restart checks the file before the daemon returns.
#ifndef PLACEGRAPH_BENCH_FAULTS_SCENARIO_H_
#define PLACEGRAPH_BENCH_FAULTS_SCENARIO_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench/faults/daemon_under_test.h"
#include "bench/faults/private_network.h"
#include "service/core/status.h"

namespace placegraph::bench {

enum class Fault { kNone, kUdpLoss, kLinkCut, kKillRestart, kDaemonDown };

struct ScenarioOptions {
  std::string name;
  Fault fault = Fault::kNone;
  int robots = 20;
  double rate_hz = 5;          // keyframes per second per robot
  double warmup_s = 5;         // publishing before the fault
  double fault_s = 30;         // the fault: loss, cut, the kill series, the daemon's downtime
  double after_s = 5;          // publishing after the fault
  int loss_percent = 0;        // kUdpLoss; kept until the last ack came
  double kill_period_s = 20;   // kKillRestart: up this long between kills
  double drain_s = 120;        // longest wait for the last acks, and for a backlog's catch-up
  Status Validate() const;
};

struct ScenarioSetup {
  std::string daemon_path;
  std::string work_dir;  // the scenario makes its own folder inside
  transport::Vendor vendor = transport::Vendor::kFastDds;
  int domain = 0;
  PrivateNetwork* network = nullptr;
};

struct Restart {
  double at_s = 0;               // since the robots started
  std::string integrity;         // of the file the killed daemon left
  uint64_t acked_at_kill = 0;    // the fleet's acknowledged keyframes then
  uint64_t sent_while_down = 0;  // keyframes the fleet sent from the kill to the relaunch
  uint64_t acked_lost = 0;       // of those, missing from the file
  uint64_t duplicates = 0;
  double first_ack_ms = -1;      // launch to the first ack (any robot); -1: none before the next kill
  double caught_up_ms = -1;      // launch until every keyframe sent before the kill is acknowledged
};

struct ScenarioResult {
  ScenarioOptions options;
  uint64_t sent = 0, acked = 0, stored = 0, duplicates = 0, acked_lost = 0;
  uint64_t write_failures = 0;
  double longest_write_ms = 0;   // the longest a robot's keyframe write blocked it (any robot)
  uint64_t dropped_datagrams = 0;
  double fault_rate = 0;         // keyframes acknowledged per second during the fault
  double overall_rate = 0;       // keyframes stored per second, first publish to last ack
  double start_first_ack_ms = -1;  // the first launch (empty file) to the first ack
  double drain_s = -1;           // publishing stopped until every keyframe was acknowledged
  bool all_acked = false;
  std::vector<Restart> restarts;
  std::string integrity;         // after the final SIGTERM
  std::optional<int> stop_code;
  std::vector<RssSample> rss;
  // Targets: nothing acknowledged lost, nothing twice, integrity ok everywhere, all acknowledged;
  // and the fault happened (datagrams dropped, every kill done with keyframes acknowledged).
  bool Passed() const;
};

Result<ScenarioResult> RunScenario(const ScenarioOptions& options, const ScenarioSetup& setup);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_FAULTS_SCENARIO_H_
