#include "bench/ingest/end_to_end.h"

#include <signal.h>

#include <chrono>
#include <thread>

#include "bench/ingest/vendor_name.h"
#include "client/client.h"
#include "client/process/child_process.h"

namespace placegraph::bench {
namespace {

// `identity`: the participant's directory in options.security_dir (unused without security).
Result<std::unique_ptr<Client>> Connect(const EndToEndOptions& options, const std::string& name,
                                        const std::string& identity) {
  ClientOptions c;
  if (!options.security_dir.empty()) {
    auto security = transport::LoadSecurityDirectory(options.security_dir + "/" + identity);
    if (!security.ok()) return security.status();
    c.security = std::move(*security);
  }
  c.vendor = options.vendor;
  c.domain_id = options.domain_id;
  c.participant_name = name;
  c.request_timeout = std::chrono::milliseconds(1000);
  return Client::Create(c);
}

}  // namespace

Result<EndToEndResult> MeasureEndToEnd(const std::vector<RobotSamples>& samples,
                                       const EndToEndOptions& options) {
  const std::string db = options.work_dir + "/bench.db";
  std::remove(db.c_str());
  std::vector<std::string> argv = {options.daemon_path, "--db", db, "--domain",
                                   std::to_string(options.domain_id), "--dds",
                                   VendorName(options.vendor), "--log-level", "warning"};
  const bool secure = !options.security_dir.empty();
  if (secure) {
    argv.insert(argv.end(), {"--security", options.security_dir + "/daemon", "--auto-create-maps"});
  }
  process::ChildProcess daemon(argv, options.work_dir + "/placegraphd");

  Result<std::unique_ptr<Client>> cli = Unavailable("no CLI with DDS Security");
  if (!secure) {
    cli = Connect(options, "bench-cli", "operator");
    if (!cli.ok()) return cli.status();
    const auto up_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!(*cli)->GetStatus().ok()) {
      if (!daemon.Running()) return Unavailable("placegraphd exited: " + daemon.Stderr());
      if (std::chrono::steady_clock::now() > up_deadline) return Timeout("placegraphd did not answer");
    }
    if (auto created = (*cli)->CreateMap(options.map_id); !created.ok()) return created.status();
  }

  std::vector<std::unique_ptr<Client>> robots;
  for (const auto& r : samples) {
    auto c = Connect(options, r.robot_id, "robots/" + r.robot_id);
    if (!c.ok()) return c.status();
    robots.push_back(std::move(c).value());
  }
  // Steady state, as in the DDS floor: each robot's writers have found the daemon's readers.
  const auto match_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (auto& r : robots) {
    for (auto t : {transport::Topic::kKeyframes, transport::Topic::kDetections}) {
      if (Status s = r->transport().Advertise(t); !s.ok()) return s;
      while (r->transport().MatchedReaders(t) < 1) {
        if (std::chrono::steady_clock::now() > match_deadline) return Timeout("robots found no daemon");
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }

  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> threads;
  std::vector<Status> failures(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    threads.emplace_back([&, i] {
      for (size_t k = 0; k < samples[i].keyframes.size(); ++k) {
        if (Status s = robots[i]->PublishKeyframe(samples[i].keyframes[k]); !s.ok()) failures[i] = s;
        if (Status s = robots[i]->PublishDetections(samples[i].detections[k]); !s.ok()) failures[i] = s;
      }
    });
  }
  for (auto& t : threads) t.join();
  for (const Status& f : failures) {
    if (!f.ok()) return f;
  }
  for (auto& r : robots) {
    if (Status s = r->WaitForAcks(std::chrono::seconds(180)); !s.ok()) return s;
  }
  EndToEndResult result;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  size_t total = 0;
  for (const auto& r : samples) total += r.keyframes.size();
  result.keyframes_per_second = static_cast<double>(total) / seconds;

  if (secure) {
    for (size_t i = 0; i < samples.size(); ++i) {
      result.keyframes_stored += robots[i]->LastAcked(options.map_id, samples[i].robot_id);
    }
  } else {
    auto status = (*cli)->GetStatus();
    if (!status.ok()) return status.status();
    for (const auto& r : status->robots) result.keyframes_stored += r.keyframes_stored;
  }
  robots.clear();
  daemon.Signal(SIGTERM);
  if (daemon.Wait(std::chrono::seconds(30)) != 0) return Internal("placegraphd did not stop cleanly");
  return result;
}

}  // namespace placegraph::bench
