#include "client/eval/daemon_mapping.h"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <algorithm>
#include <condition_variable>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "client/process/child_process.h"
#include "client/sim/fleet_publisher.h"

namespace placegraph::eval {
namespace {

using Clock = std::chrono::steady_clock;

// Makes sure every participant this process and its child start loads the loopback profile.
void UseLoopbackProfile() {
  if (std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE") == nullptr) {
    setenv("FASTRTPS_DEFAULT_PROFILES_FILE", PLACEGRAPH_LOOPBACK_PROFILE, 1);
  }
  setenv("PLACEGRAPH_LOOPBACK_ONLY", "1", 1);
}

Result<std::filesystem::path> MakeWorkDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "placegraph-eval-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) return Internal("cannot create a temporary folder under " + pattern);
  return std::filesystem::path(pattern);
}

Status Publish(Client& client, const RunSample& sample) {
  return std::visit(
      [&](const auto& s) -> Status {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, core::Keyframe>) return client.PublishKeyframe(s);
        if constexpr (std::is_same_v<T, core::DetectionSet>) return client.PublishDetections(s);
        if constexpr (std::is_same_v<T, core::Scan>) return client.PublishScan(s);
        if constexpr (std::is_same_v<T, core::LoopClosure>) return client.PublishLoopClosure(s);
        if constexpr (std::is_same_v<T, core::CategoryVector>) return client.PublishCategoryVector(s);
      },
      sample);
}

// The robot a sample belongs to.
const std::string& RobotOf(const RunSample& sample) {
  return std::visit([](const auto& s) -> const std::string& { return s.robot_id; }, sample);
}

// Each robot's samples in the run's order; with detections_first, a keyframe's detections and
// scans move before it.
std::map<std::string, std::vector<RunSample>> SamplesByRobot(const EvalRun& run, bool detections_first) {
  std::map<std::string, std::vector<RunSample>> robots;
  for (const RunSample& sample : run.samples) robots[RobotOf(sample)].push_back(sample);
  if (!detections_first) return robots;
  for (auto& [robot, samples] : robots) {
    std::map<uint64_t, std::vector<RunSample>> early;  // by keyframe id
    for (const RunSample& sample : samples) {
      if (const auto* d = std::get_if<core::DetectionSet>(&sample)) early[d->keyframe_id].push_back(sample);
      if (const auto* c = std::get_if<core::Scan>(&sample); c && c->keyframe_id != 0) early[c->keyframe_id].push_back(sample);
      if (const auto* v = std::get_if<core::CategoryVector>(&sample)) early[v->keyframe_id].push_back(sample);
    }
    std::vector<RunSample> reordered;
    for (const RunSample& sample : samples) {
      if (const auto* k = std::get_if<core::Keyframe>(&sample)) {
        for (RunSample& e : early[k->keyframe_id]) reordered.push_back(std::move(e));
        early.erase(k->keyframe_id);
        reordered.push_back(sample);
      } else if (std::holds_alternative<core::LoopClosure>(sample) ||
                 (std::holds_alternative<core::Scan>(sample) && std::get<core::Scan>(sample).keyframe_id == 0)) {
        reordered.push_back(sample);
      }
    }
    for (auto& [id, rest] : early) {  // of keyframes the robot never sent
      for (RunSample& e : rest) reordered.push_back(std::move(e));
    }
    samples = std::move(reordered);
  }
  return robots;
}

// The stamp a sample is published at: its keyframe's (a keyframe's own; the newest keyframe's
// before it for the rest).
int64_t PublishStamp(const RunSample& sample, int64_t newest_keyframe_stamp) {
  if (const auto* k = std::get_if<core::Keyframe>(&sample)) return k->stamp_ns;
  return newest_keyframe_stamp;
}

// Waits until every robot has matched its writers, then lets them start together.
class StartLine {
 public:
  explicit StartLine(size_t robots) : waiting_(robots) {}
  // False when a robot failed before the start: the others give up too.
  bool Arrive(bool ready) {
    std::unique_lock<std::mutex> lock(mutex_);
    failed_ = failed_ || !ready;
    if (--waiting_ == 0) {
      start_ = Clock::now();
      cv_.notify_all();
    }
    cv_.wait(lock, [&] { return waiting_ == 0; });
    return !failed_;
  }
  Clock::time_point start() const { return start_; }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  size_t waiting_;
  bool failed_ = false;
  Clock::time_point start_;
};

// One robot: its own participant, its writers matched, then (all robots together) its samples
// paced by stamp from `first_stamp`, after `delay`; waits for its acks and for DDS to deliver the
// rest. Rejects are errors (a run the daemon refuses is no evaluation).
Status PublishAsRobot(const std::string& robot, const std::vector<RunSample>& samples, const DaemonRunOptions& options,
                      std::chrono::milliseconds delay, const std::string& map_id, int64_t first_stamp,
                      StartLine& start_line) {
  ClientOptions client_options;
  client_options.domain_id = options.domain;
  client_options.require_loopback = true;
  client_options.request_timeout = std::chrono::milliseconds(1000);
  client_options.participant_name = "placegraph-eval-" + robot;
  auto client = Client::Create(client_options);
  Status matched = client.ok() ? sim::WaitForIngestReaders(**client, options.start_timeout) : client.status();
  if (!start_line.Arrive(matched.ok())) return matched.ok() ? Unavailable("another robot did not start") : matched;
  const Clock::time_point start = start_line.start() + delay;
  int in_burst = 0;
  int64_t stamp = first_stamp;
  for (const RunSample& sample : samples) {
    stamp = PublishStamp(sample, stamp);
    const auto due = start + std::chrono::nanoseconds(static_cast<int64_t>(
                                 static_cast<double>(stamp - first_stamp) / options.arrival.speedup));
    std::this_thread::sleep_until(due);
    if (Status s = Publish(**client, sample); !s.ok()) return s;
    if (options.arrival.burst > 0 && ++in_burst == options.arrival.burst) {
      in_burst = 0;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  if (Status s = (*client)->WaitForAcks(options.ack_timeout); !s.ok()) return s;
  if (Status s = (*client)->WaitForDelivery(options.ack_timeout); !s.ok()) return s;
  for (const core::Reject& reject : (*client)->Rejects()) {
    if (reject.map_id == map_id && reject.robot_id == robot) {
      return FailedPrecondition("placegraphd rejected a sample of " + reject.robot_id + ": " + reject.message);
    }
  }
  return Status::Ok();
}

// Every robot at once, each in its own thread (ArrivalPlan); the first error.
Status PublishAsRobots(const EvalRun& run, const DaemonRunOptions& options) {
  const auto robots = SamplesByRobot(run, options.arrival.detections_first);
  std::vector<std::string> ids;
  for (const auto& [robot, samples] : robots) ids.push_back(robot);
  if (options.arrival.reverse_start) std::reverse(ids.begin(), ids.end());
  int64_t first_stamp = std::numeric_limits<int64_t>::max();
  for (const RunSample& sample : run.samples) {
    if (const auto* k = std::get_if<core::Keyframe>(&sample)) first_stamp = std::min(first_stamp, k->stamp_ns);
  }
  StartLine start_line(ids.size());
  std::vector<Status> results(ids.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < ids.size(); ++i) {
    threads.emplace_back([&, i] {
      results[i] = PublishAsRobot(ids[i], robots.at(ids[i]), options, options.arrival.stagger * static_cast<int>(i),
                                  run.map_id, first_stamp, start_line);
    });
  }
  for (std::thread& t : threads) t.join();
  for (const Status& s : results) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status WaitUntilServing(Client& client, process::ChildProcess& daemon, std::chrono::seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    if (!daemon.Running()) return Unavailable("placegraphd exited at start: " + daemon.Stderr());
    if (client.GetStatus().ok()) return Status::Ok();
  }
  return Timeout("placegraphd did not answer a status query within " + std::to_string(timeout.count()) + " s");
}

// Reads the map until its keyframe places stop changing for options.settle: the daemon segments
// after commit and culls when idle, so the acknowledgement alone does not mean the map is final.
Result<DaemonMap> ReadSettledMap(Client& client, const std::string& map_id, const DaemonRunOptions& options) {
  const auto deadline = Clock::now() + options.settle_timeout;
  auto last = ReadDaemonMap(client, map_id);
  if (!last.ok()) return last;
  auto stable_since = Clock::now();
  while (Clock::now() - stable_since < options.settle) {
    if (Clock::now() > deadline) {
      return Timeout("the places of map '" + map_id + "' still changed after " +
                     std::to_string(options.settle_timeout.count()) + " s");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    auto next = ReadDaemonMap(client, map_id);
    if (!next.ok()) return next;
    if (next->map.place_of != last->map.place_of || next->map.edges != last->map.edges) {
      stable_since = Clock::now();
    }
    last = std::move(next);
  }
  return last;
}

// A client of the daemon on options.domain, once it answers.
Result<std::unique_ptr<Client>> ServingClient(const DaemonRunOptions& options, process::ChildProcess& daemon) {
  ClientOptions client_options;
  client_options.domain_id = options.domain;
  client_options.require_loopback = true;
  client_options.request_timeout = std::chrono::milliseconds(1000);
  client_options.participant_name = "placegraph-eval";
  auto client = Client::Create(client_options);
  if (!client.ok()) return client.status();
  if (Status s = WaitUntilServing(**client, daemon, options.start_timeout); !s.ok()) return s;
  return client;
}

Result<DaemonMap> PublishAndRead(const EvalRun& run, const DaemonRunOptions& options, process::ChildProcess& daemon,
                                 const AfterSettled& after_settled = nullptr) {
  auto client = ServingClient(options, daemon);
  if (!client.ok()) return client.status();
  if (auto created = (*client)->CreateMap(run.map_id); !created.ok()) return created.status();
  if (Status s = PublishAsRobots(run, options); !s.ok()) return s;
  auto map = ReadSettledMap(**client, run.map_id, options);
  if (!map.ok()) return map;
  if (map->keyframes.size() != run.keyframe_order.size()) {
    return Internal("placegraphd lists " + std::to_string(map->keyframes.size()) + " keyframes of map '" +
                    run.map_id + "', the run has " + std::to_string(run.keyframe_order.size()));
  }
  if (after_settled) {
    if (Status s = after_settled(**client); !s.ok()) return s;
  }
  return map;
}

}  // namespace

Status DaemonRunOptions::Validate() const {
  if (placegraphd.empty() || !std::filesystem::exists(placegraphd)) {
    return InvalidArgument("placegraphd binary not found: '" + placegraphd.string() + "'");
  }
  if (domain < 0 || domain > 232) return InvalidArgument("domain must be in [0, 232]");
  if (start_timeout.count() <= 0 || ack_timeout.count() <= 0 || settle.count() <= 0 ||
      settle_timeout.count() <= 0) {
    return InvalidArgument("every daemon run timeout must be > 0");
  }
  if (!(arrival.speedup > 0.0)) return InvalidArgument("arrival.speedup must be > 0");
  if (arrival.burst < 0 || arrival.stagger.count() < 0) return InvalidArgument("arrival burst and stagger must be >= 0");
  return Status::Ok();
}

namespace {

// Runs `sessions` one after the other, each against a fresh placegraphd on one file in a
// temporary folder, stopping each daemon with SIGTERM; the folder is kept when anything fails.
Status WithDaemons(const DaemonRunOptions& options,
                   const std::vector<std::function<Status(process::ChildProcess&)>>& sessions) {
  if (Status s = options.Validate(); !s.ok()) return s;
  UseLoopbackProfile();
  auto dir = MakeWorkDir();
  if (!dir.ok()) return dir.status();
  Status status = Status::Ok();
  for (size_t i = 0; i < sessions.size() && status.ok(); ++i) {
    process::ChildProcess daemon({options.placegraphd.string(), "--db", (*dir / "map.db").string(), "--domain",
                                  std::to_string(options.domain), "--loopback-only",
                                  "--ablate",
                                  std::string(AblationName(i > 0 && options.restart_ablation ? *options.restart_ablation
                                                                                            : options.ablation))},
                                 (*dir / ("placegraphd-" + std::to_string(i + 1))).string());
    status = sessions[i](daemon);
    daemon.Signal(SIGTERM);
    const std::optional<int> exit_code = daemon.Wait(std::chrono::seconds(20));
    if (status.ok() && exit_code != 0) {
      status = Internal("placegraphd did not stop cleanly (exit " + (exit_code ? std::to_string(*exit_code) : "none") +
                        ")");
    }
  }  // the destructor kills a daemon that did not stop
  if (!status.ok()) {
    // Keep the daemons' logs for whoever reads the error.
    return Status(status.code(), status.message() + " (daemon logs in " + dir->string() + ")");
  }
  std::error_code ignored;
  std::filesystem::remove_all(*dir, ignored);
  return Status::Ok();
}

}  // namespace

Result<DaemonMap> MapThroughDaemon(const EvalRun& run, const DaemonRunOptions& options,
                                   const AfterSettled& after_settled) {
  DaemonMap map;
  Status s = WithDaemons(options, {[&](process::ChildProcess& daemon) -> Status {
                           auto published = PublishAndRead(run, options, daemon, after_settled);
                           if (!published.ok()) return published.status();
                           map = std::move(published).value();
                           return Status::Ok();
                         }});
  if (!s.ok()) return s;
  return map;
}

Result<RestartedMaps> MapThroughDaemonAndRestart(const EvalRun& run, const DaemonRunOptions& options) {
  RestartedMaps maps;
  Status s = WithDaemons(options, {[&](process::ChildProcess& daemon) -> Status {
                                     auto published = PublishAndRead(run, options, daemon);
                                     if (!published.ok()) return published.status();
                                     maps.before = std::move(published).value();
                                     return Status::Ok();
                                   },
                                   [&](process::ChildProcess& daemon) -> Status {
                                     auto client = ServingClient(options, daemon);
                                     if (!client.ok()) return client.status();
                                     std::mutex events_mutex;
                                     Status subscribed = (*client)->OnMapEvent([&](const core::MapEvent& e) {
                                       std::lock_guard<std::mutex> lock(events_mutex);
                                       if (e.map_id == run.map_id) maps.events_after.push_back(e);
                                     });
                                     if (!subscribed.ok()) return subscribed;
                                     auto rebuilt = ReadSettledMap(**client, run.map_id, options);
                                     if (!rebuilt.ok()) return rebuilt.status();
                                     std::lock_guard<std::mutex> lock(events_mutex);
                                     maps.after = std::move(rebuilt).value();
                                     return Status::Ok();
                                   }});
  if (!s.ok()) return s;
  return maps;
}

std::filesystem::path DefaultPlacegraphdPath() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = self.parent_path() / ".." / ".." / "service" / "daemon" / "placegraphd";
    if (std::filesystem::exists(beside)) return beside.lexically_normal();
  }
  if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    for (std::string d; std::getline(dirs, d, ':');) {
      const auto candidate = std::filesystem::path(d) / "placegraphd";
      if (!d.empty() && access(candidate.c_str(), X_OK) == 0) return candidate;
    }
  }
  return {};
}

}  // namespace placegraph::eval
