#include "bench/faults/robot_fleet.h"

#include <algorithm>

namespace placegraph::bench {
namespace {

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Result<std::unique_ptr<RobotFleet>> RobotFleet::Create(const RobotFleetOptions& options) {
  std::unique_ptr<RobotFleet> fleet(new RobotFleet(options));
  SampleSetOptions samples;
  samples.robots = options.robots;
  samples.keyframes_per_robot = options.keyframes_per_robot;
  samples.map_id = options.map_id;
  std::vector<RobotSamples> set = MakeSampleSet(samples);
  for (RobotSamples& s : set) {
    auto robot = std::make_unique<Robot>();
    // MakeSampleSet names robots bench-robot-N; a scenario names its own.
    const std::string id = options.robot_prefix + s.robot_id.substr(s.robot_id.rfind('-'));
    for (auto& k : s.keyframes) k.robot_id = id;
    for (auto& d : s.detections) d.robot_id = id;
    s.robot_id = id;
    robot->samples = std::move(s);
    ClientOptions c;
    c.vendor = options.vendor;
    c.domain_id = options.domain_id;
    c.participant_name = id;
    auto client = Client::Create(c);
    if (!client.ok()) return client.status();
    robot->client = std::move(client).value();
    robot->client->OnAck([f = fleet.get()](const core::Ack&) { f->OnAck(); });
    fleet->robots_.push_back(std::move(robot));
  }
  return fleet;
}

RobotFleet::~RobotFleet() { StopPublishing(); }

void RobotFleet::Start() {
  if (!threads_.empty()) return;
  for (size_t r = 0; r < robots_.size(); ++r) threads_.emplace_back([this, r] { Publish(r); });
}

void RobotFleet::StopPublishing() {
  stop_ = true;
  // A write under way finishes first, so what the robots sent no longer changes afterwards.
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void RobotFleet::Publish(size_t index) {
  Robot& robot = *robots_[index];
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options_.rate_hz));
  // Robots start a little apart, as a fleet does, not all in one instant.
  auto next = std::chrono::steady_clock::now() + period * static_cast<int64_t>(index) / static_cast<int64_t>(robots_.size());
  for (size_t k = 0; k < robot.samples.keyframes.size() && !stop_; ++k) {
    std::this_thread::sleep_until(next);
    next += period;  // behind schedule (a blocked write) it catches up, as queued keyframes would
    const int64_t began = NowNs();
    // A refused write is retried: a robot keeps a keyframe until its transport takes it.
    bool taken = false;
    while (!(taken = robot.client->PublishKeyframe(robot.samples.keyframes[k]).ok()) && !stop_) {
      ++robot.write_failures;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!taken) break;
    robot.sent = k + 1;
    while (!stop_ && !robot.client->PublishDetections(robot.samples.detections[k]).ok()) {
      ++robot.write_failures;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    robot.longest_write_ns = std::max<int64_t>(robot.longest_write_ns, NowNs() - began);
  }
}

void RobotFleet::OnAck() {
  int64_t none = 0;
  const int64_t now = NowNs();
  if (now >= restart_ns_.load()) first_ack_ns_.compare_exchange_strong(none, now);
}

std::vector<RobotProgress> RobotFleet::Progress() const {
  std::vector<RobotProgress> progress;
  for (const auto& robot : robots_) {
    RobotProgress p;
    p.robot_id = robot->samples.robot_id;
    p.sent = robot->sent;
    p.acked = robot->client->LastAcked(options_.map_id, p.robot_id);
    p.write_failures = robot->write_failures;
    p.longest_write_ms = static_cast<double>(robot->longest_write_ns) / 1e6;
    progress.push_back(p);
  }
  return progress;
}

uint64_t RobotFleet::TotalSent() const {
  uint64_t total = 0;
  for (const auto& robot : robots_) total += robot->sent;
  return total;
}

uint64_t RobotFleet::TotalAcked() const {
  uint64_t total = 0;
  for (const auto& robot : robots_) total += robot->client->LastAcked(options_.map_id, robot->samples.robot_id);
  return total;
}

bool RobotFleet::WaitForAcks(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    bool all = true;
    for (const RobotProgress& p : Progress()) all = all && p.acked >= p.sent;
    if (all) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void RobotFleet::MarkRestart() {
  first_ack_ns_ = 0;
  restart_ns_ = NowNs();
}

double RobotFleet::FirstAckSinceMs() const {
  const int64_t first = first_ack_ns_;
  return first == 0 ? -1.0 : static_cast<double>(first - restart_ns_.load()) / 1e6;
}

}  // namespace placegraph::bench
