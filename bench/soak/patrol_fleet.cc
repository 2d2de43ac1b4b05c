#include "bench/soak/patrol_fleet.h"

#include <chrono>
#include <cmath>

#include "bench/restart/room_scan.h"
#include "service/core/place_graph.h"

namespace placegraph::bench {
namespace {

SyntheticFloorOptions FloorOf(const PatrolFleetOptions& options) {
  SyntheticFloorOptions floor;
  floor.robots = options.robots;
  floor.rows = options.rows;
  floor.rooms_per_row = options.rooms_per_row;
  floor.map_id = options.map_id;
  return floor;
}

int64_t WallNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

core::DetectionSet RoomDetections(const core::Keyframe& keyframe, double room_size_m) {
  core::DetectionSet set;
  set.map_id = keyframe.map_id;
  set.robot_id = keyframe.robot_id;
  set.keyframe_id = keyframe.keyframe_id;
  set.stamp_ns = keyframe.stamp_ns;
  const auto room_x = static_cast<uint64_t>(keyframe.pose.translation.x() / room_size_m);
  const auto room_y = static_cast<uint64_t>(keyframe.pose.translation.y() / room_size_m);
  const uint64_t room = room_y * 1000 + room_x;
  // Two or three objects a room, of classes its number picks: rooms differ in what they hold.
  for (uint64_t i = 0; i < 2 + room % 2; ++i) {
    core::Detection d;
    d.class_id = static_cast<uint16_t>((room * 7 + i * 13) % core::kObjectClassCount);
    d.confidence = 0.9f;
    d.bbox_cx = 0.2f + 0.3f * static_cast<float>(i);
    d.bbox_cy = 0.5f;
    d.bbox_w = d.bbox_h = 0.1f;
    d.bearing_rad = 0.4f - 0.4f * static_cast<float>(i);
    set.detections.push_back(d);
  }
  return set;
}

PatrolFleet::PatrolFleet(PatrolFleetOptions options) : options_(std::move(options)), floor_(FloorOf(options_)) {}

Result<std::unique_ptr<PatrolFleet>> PatrolFleet::Create(const PatrolFleetOptions& options) {
  std::unique_ptr<PatrolFleet> fleet(new PatrolFleet(options));
  for (int r = 0; r < options.robots; ++r) {
    auto robot = std::make_unique<Robot>();
    robot->id = "soak-robot-" + std::to_string(r + 1);
    ClientOptions c;
    c.vendor = options.vendor;
    c.domain_id = options.domain_id;
    c.require_loopback = true;
    c.participant_name = robot->id;
    auto client = Client::Create(c);
    if (!client.ok()) return client.status();
    robot->client = std::move(client).value();
    // Every robot's participant hears every reject: each counts its own.
    robot->client->OnReject([f = fleet.get(), id = robot->id](const core::Reject& reject) {
      if (reject.robot_id == id) f->OnReject(reject);
    });
    fleet->robots_.push_back(std::move(robot));
  }
  return fleet;
}

PatrolFleet::~PatrolFleet() { Stop(); }

void PatrolFleet::OnReject(const core::Reject& reject) {
  ++rejects_;
  std::lock_guard lock(reject_mutex_);
  auto& [count, message] = rejects_by_reason_[std::string(core::RejectReasonName(reject.reason))];
  if (count++ == 0) message = reject.message;
}

std::string PatrolFleet::RejectSummary() const {
  std::lock_guard lock(reject_mutex_);
  std::string summary;
  for (const auto& [reason, seen] : rejects_by_reason_) {
    summary += (summary.empty() ? "" : ", ") + reason + " " + std::to_string(seen.first) + " (" + seen.second + ")";
  }
  return summary.empty() ? "none" : summary;
}

Status PatrolFleet::WaitForDaemon(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (auto& robot : robots_) {
    for (auto topic : {transport::Topic::kKeyframes, transport::Topic::kDetections, transport::Topic::kScans}) {
      if (Status s = robot->client->transport().Advertise(topic); !s.ok()) return s;
      while (robot->client->transport().MatchedReaders(topic) < 1) {
        if (std::chrono::steady_clock::now() > deadline) return Timeout(robot->id + " found no daemon");
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }
  return Status::Ok();
}

void PatrolFleet::Start() {
  if (!threads_.empty()) return;
  for (size_t r = 0; r < robots_.size(); ++r) threads_.emplace_back([this, r] { Patrol(r); });
}

void PatrolFleet::Stop() {
  stop_ = true;
  for (auto& t : threads_) {
    if (t.joinable()) t.join();
  }
}

core::Keyframe PatrolFleet::KeyframeOf(size_t robot, uint64_t k, int64_t stamp_ns) const {
  // Robots sharing a row start spread along it, so no two stand in one spot.
  const int rows = options_.rows;
  const uint64_t per_row = static_cast<uint64_t>(floor_.options().room_size_m * options_.rooms_per_row /
                                                 floor_.options().step_m);
  const uint64_t sharing = (robots_.size() + static_cast<size_t>(rows) - 1) / static_cast<size_t>(rows);
  const uint64_t phase = (robot / static_cast<size_t>(rows)) * per_row / sharing;
  core::Keyframe keyframe = floor_.At((k + phase) * robots_.size() + robot);
  keyframe.robot_id = robots_[robot]->id;
  keyframe.keyframe_id = k + 1;
  keyframe.stamp_ns = stamp_ns;
  return keyframe;
}

template <typename Send>
bool PatrolFleet::Retried(Send&& send) {
  // A robot keeps a sample until its transport takes it.
  while (!send().ok()) {
    if (stop_) return false;
    ++retries_;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

void PatrolFleet::Patrol(size_t index) {
  Robot& robot = *robots_[index];
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / options_.rate_hz));
  // Robots tick a little apart, as a fleet does, not all in one instant.
  auto next = std::chrono::steady_clock::now() + period * static_cast<int64_t>(index) / static_cast<int64_t>(robots_.size());
  for (uint64_t k = 0; !stop_; ++k) {
    std::this_thread::sleep_until(next);
    next += period;  // behind schedule (a blocked write) it catches up, as a robot's queue would
    const core::Keyframe keyframe = KeyframeOf(index, k, WallNs());
    if (!Retried([&] { return robot.client->PublishKeyframe(keyframe); })) break;
    robot.sent = k + 1;
    const core::DetectionSet detections = RoomDetections(keyframe, floor_.options().room_size_m);
    if (!Retried([&] { return robot.client->PublishDetections(detections); })) break;
    const core::Scan scan = RoomScanAt(keyframe, RoomScanOptions{});
    if (!Retried([&] { return robot.client->PublishScan(scan); })) break;
  }
}

uint64_t PatrolFleet::KeyframesSent() const {
  uint64_t total = 0;
  for (const auto& robot : robots_) total += robot->sent;
  return total;
}

uint64_t PatrolFleet::KeyframesAcked() const {
  uint64_t total = 0;
  for (const auto& robot : robots_) total += robot->client->LastAcked(options_.map_id, robot->id);
  return total;
}

}  // namespace placegraph::bench
