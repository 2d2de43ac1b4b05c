#include "bench/faults/scenario.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include "bench/faults/robot_fleet.h"
#include "bench/faults/stored_keyframes.h"

namespace placegraph::bench {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Clock::duration Seconds(double s) { return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)); }

void SleepFor(double seconds) {
  if (seconds > 0) std::this_thread::sleep_for(Seconds(seconds));
}

// Waits up to `seconds` for the first ack after the fleet's last MarkRestart.
void WaitForFirstAck(const RobotFleet& fleet, double seconds) {
  const auto deadline = Clock::now() + Seconds(seconds);
  while (fleet.FirstAckSinceMs() < 0 && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

// The file the killed daemon left, against what the robots had acknowledged by then.
Restart CheckAfterKill(DaemonUnderTest& daemon, const RobotFleet& fleet, const std::string& map_id, double at_s) {
  Restart restart;
  restart.at_s = at_s;
  // An ack the daemon sent just before it died may still be on its way.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::vector<RobotProgress> progress = fleet.Progress();
  for (const RobotProgress& p : progress) {
    restart.acked_at_kill += p.acked;
    restart.sent_while_down -= p.sent;  // Relaunch adds what was sent by then
  }
  auto stored = ReadStoredKeyframes(daemon.db_path(), map_id);
  if (!stored.ok()) {
    restart.integrity = stored.status().ToString();
    return restart;
  }
  restart.integrity = stored->integrity;
  const StoreCheck check = CheckStore(*stored, progress);
  restart.acked_lost = check.acked_lost;
  restart.duplicates = check.duplicates;
  return restart;
}

// Restarts the daemon and waits, until `until`, for the first ack and for every keyframe sent
// before the kill to be acknowledged.
Status Relaunch(DaemonUnderTest& daemon, RobotFleet& fleet, Restart& restart, Clock::time_point until) {
  const std::vector<RobotProgress> before = fleet.Progress();
  for (const RobotProgress& p : before) restart.sent_while_down += p.sent;
  fleet.MarkRestart();
  const auto launched = Clock::now();
  if (Status s = daemon.Launch(); !s.ok()) return s;
  while (Clock::now() < until && restart.caught_up_ms < 0) {
    if (restart.first_ack_ms < 0) restart.first_ack_ms = fleet.FirstAckSinceMs();
    const std::vector<RobotProgress> now = fleet.Progress();
    bool caught_up = true;
    for (size_t r = 0; r < now.size(); ++r) caught_up = caught_up && now[r].acked >= before[r].sent;
    if (caught_up && restart.first_ack_ms >= 0) {
      restart.caught_up_ms = std::chrono::duration<double, std::milli>(Clock::now() - launched).count();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (restart.first_ack_ms < 0) restart.first_ack_ms = fleet.FirstAckSinceMs();
  return Status::Ok();
}

// The fault itself, from the end of the warm-up to its end.
Status InjectFault(const ScenarioOptions& o, const ScenarioSetup& setup, DaemonUnderTest& daemon, RobotFleet& fleet,
                   const std::string& map_id, Clock::time_point started, ScenarioResult& result) {
  switch (o.fault) {
    case Fault::kNone:
      SleepFor(o.fault_s);
      return Status::Ok();
    case Fault::kUdpLoss:
      if (Status s = setup.network->SetUdpLoss(o.loss_percent); !s.ok()) return s;
      SleepFor(o.fault_s);
      return Status::Ok();
    case Fault::kLinkCut: {
      if (Status s = setup.network->SetLinkUp(false); !s.ok()) return s;
      SleepFor(o.fault_s);
      return setup.network->SetLinkUp(true);
    }
    case Fault::kKillRestart: {
      const auto end = Clock::now() + Seconds(o.fault_s);
      for (auto next = Clock::now() + Seconds(o.kill_period_s); next <= end + std::chrono::milliseconds(1);
           next += Seconds(o.kill_period_s)) {
        std::this_thread::sleep_until(next);
        daemon.Kill();
        result.restarts.push_back(CheckAfterKill(daemon, fleet, map_id, SecondsSince(started)));
        const auto until = next + Seconds(o.kill_period_s);
        if (Status s = Relaunch(daemon, fleet, result.restarts.back(), until); !s.ok()) return s;
      }
      std::this_thread::sleep_until(end);
      return Status::Ok();
    }
    case Fault::kDaemonDown: {
      daemon.Kill();
      result.restarts.push_back(CheckAfterKill(daemon, fleet, map_id, SecondsSince(started)));
      SleepFor(o.fault_s);
      // Caught up means every keyframe sent while it was down, without the robot sending again.
      return Relaunch(daemon, fleet, result.restarts.back(), Clock::now() + Seconds(o.drain_s));
    }
  }
  return Status::Ok();
}

}  // namespace

Status ScenarioOptions::Validate() const {
  if (robots < 1) return InvalidArgument(name + ": robots must be at least 1");
  if (!(rate_hz > 0)) return InvalidArgument(name + ": rate_hz must be > 0");
  if (warmup_s < 0 || fault_s < 0 || after_s < 0) return InvalidArgument(name + ": phase lengths must be >= 0");
  if (fault == Fault::kUdpLoss && (loss_percent < 1 || loss_percent > 99)) {
    return InvalidArgument(name + ": loss_percent must be in 1..99");
  }
  if (fault == Fault::kKillRestart && !(kill_period_s > 0 && kill_period_s <= fault_s)) {
    return InvalidArgument(name + ": kill_period_s must be in (0, fault_s]");
  }
  return Status::Ok();
}

bool ScenarioResult::Passed() const {
  bool ok = all_acked && acked_lost == 0 && duplicates == 0 && integrity == "ok" && stop_code == 0;
  // A fault that did not happen, or hit a daemon with nothing acknowledged, proves nothing.
  if (options.fault == Fault::kUdpLoss) ok = ok && dropped_datagrams > 0;
  if (options.fault == Fault::kKillRestart || options.fault == Fault::kDaemonDown) {
    const size_t kills = options.fault == Fault::kDaemonDown
                             ? 1
                             : static_cast<size_t>(std::floor(options.fault_s / options.kill_period_s + 1e-9));
    ok = ok && restarts.size() == kills && restarts.front().acked_at_kill > 0;
  }
  // A backlog must be taken in by the restarted daemon within drain_s, without the robot's help.
  if (options.fault == Fault::kDaemonDown) ok = ok && restarts.front().caught_up_ms >= 0;
  for (const Restart& r : restarts) ok = ok && r.integrity == "ok" && r.acked_lost == 0 && r.duplicates == 0;
  return ok;
}

Result<ScenarioResult> RunScenario(const ScenarioOptions& o, const ScenarioSetup& setup) {
  if (Status s = o.Validate(); !s.ok()) return s;
  const std::string dir = setup.work_dir + "/" + o.name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ScenarioResult result;
  result.options = o;
  const std::string map_id = "faults-" + o.name;

  RobotFleetOptions f;
  f.vendor = setup.vendor;
  f.domain_id = setup.domain;
  f.map_id = map_id;
  f.robot_prefix = o.name;
  f.robots = o.robots;
  f.rate_hz = o.rate_hz;
  // The daemon stays down a little past fault_s (the file is checked first): a second's more
  // keyframes make the backlog built while it is down the whole of rate x fault_s.
  const double down_margin_s = o.fault == Fault::kDaemonDown ? 1 : 0;
  f.keyframes_per_robot = static_cast<int>(std::ceil(o.rate_hz * (o.warmup_s + o.fault_s + o.after_s + down_margin_s)));
  auto fleet = RobotFleet::Create(f);
  if (!fleet.ok()) return fleet.status();
  DaemonUnderTest daemon(setup.daemon_path, dir, setup.vendor, setup.domain);

  // The robots publish from the start; their first samples wait in history until it serves.
  (*fleet)->MarkRestart();
  if (Status s = daemon.Launch(); !s.ok()) return s;
  const auto started = Clock::now();
  (*fleet)->Start();
  WaitForFirstAck(**fleet, 60);
  result.start_first_ack_ms = (*fleet)->FirstAckSinceMs();
  SleepFor(o.warmup_s - SecondsSince(started));

  const uint64_t acked_before = (*fleet)->TotalAcked();
  const auto fault_started = Clock::now();
  if (Status s = InjectFault(o, setup, daemon, **fleet, map_id, started, result); !s.ok()) return s;
  result.fault_rate = static_cast<double>((*fleet)->TotalAcked() - acked_before) / SecondsSince(fault_started);
  SleepFor(o.after_s);

  (*fleet)->StopPublishing();
  const auto stopped = Clock::now();
  result.all_acked = (*fleet)->WaitForAcks(std::chrono::milliseconds(static_cast<int64_t>(o.drain_s * 1000)));
  if (result.all_acked) result.drain_s = SecondsSince(stopped);
  const double run_s = SecondsSince(started);
  if (o.fault == Fault::kUdpLoss) {
    result.dropped_datagrams = setup.network->DroppedDatagrams();
    if (Status s = setup.network->SetUdpLoss(0); !s.ok()) return s;
  }
  result.stop_code = daemon.Stop();
  result.rss = daemon.RssSamples();

  const std::vector<RobotProgress> progress = (*fleet)->Progress();
  for (const RobotProgress& p : progress) {
    result.sent += p.sent;
    result.acked += p.acked;
    result.write_failures += p.write_failures;
    result.longest_write_ms = std::max(result.longest_write_ms, p.longest_write_ms);
  }
  auto stored = ReadStoredKeyframes(daemon.db_path(), map_id);
  if (!stored.ok()) return stored.status();
  result.integrity = stored->integrity;
  const StoreCheck check = CheckStore(*stored, progress);
  result.stored = check.stored;
  result.duplicates = check.duplicates;
  result.acked_lost = check.acked_lost;
  result.overall_rate = static_cast<double>(result.stored) / run_s;
  return result;
}

}  // namespace placegraph::bench
