#include "client/replay/replay_plan.h"

#include <algorithm>
#include <cmath>

namespace placegraph::replay {
namespace {

constexpr size_t kMaxIdLength = 64;
constexpr int64_t kMinStampStepNs = 1'000'000;

Status ValidateId(const std::string& id, const char* what) {
  if (id.empty() || id.size() > kMaxIdLength) {
    return InvalidArgument(std::string(what) + " must have 1 to 64 characters, has " + std::to_string(id.size()));
  }
  return Status::Ok();
}

}  // namespace

Status ReplayOptions::Validate() const {
  if (Status s = ValidateId(map_id, "map id"); !s.ok()) return s;
  if (Status s = ValidateId(robot_id, "robot id"); !s.ok()) return s;
  if (!(keyframe_distance_m >= 0.0)) return InvalidArgument("keyframe_distance_m must be >= 0");
  if (!(range_max_m >= 0.0)) return InvalidArgument("range_max_m must be >= 0");
  if (!(return_quality >= 10.f && return_quality <= 1000.f)) return InvalidArgument("return_quality must be in [10, 1000]");
  return Status::Ok();
}

Result<ReplayPlan> PlanReplay(const CarmenLog& log, const ReplayOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  ReplayPlan plan;
  plan.robot_laser = std::any_of(log.scans.begin(), log.scans.end(), [](const CarmenScan& s) { return s.robot_laser; });
  const double laser_offset = plan.robot_laser ? 0.0 : log.NumericParam("robot_frontlaser_offset", 0.0);

  size_t taken = 0, seen = 0;
  uint64_t keyframe_id = 0;
  int64_t last_stamp = 0;
  double first_timestamp = 0.0;
  Eigen::Vector2d last_keyframe = Eigen::Vector2d::Zero();
  for (const CarmenScan& line : log.scans) {
    if (line.robot_laser != plan.robot_laser) continue;
    if (seen++ < options.first_scan) continue;
    if (options.max_scans > 0 && taken == options.max_scans) break;
    const LaserGeometry geometry = line.robot_laser ? RobotLaserGeometry(line.stated, options.range_max_m)
                                                    : FlaserGeometry(line.ranges_m.size(), log, options.range_max_m);
    if (taken == 0) {
      plan.geometry = geometry;
      plan.beams = line.ranges_m.size();
      first_timestamp = line.timestamp_s;
    }
    const int64_t logged = options.start_stamp_ns +
                           static_cast<int64_t>(std::llround((line.timestamp_s - first_timestamp) * 1e9));
    const int64_t stamp = taken == 0 ? options.start_stamp_ns : std::max(logged, last_stamp + kMinStampStepNs);
    last_stamp = stamp;

    // FLASER poses are the robot's; the laser sits robot_frontlaser_offset ahead of it.
    const core::Pose robot = core::Pose::Planar(line.x, line.y, line.theta);
    const Eigen::Vector2d position(line.x, line.y);
    const bool keyframe = taken == 0 || (position - last_keyframe).norm() >= options.keyframe_distance_m;
    if (keyframe) {
      core::Keyframe k;
      k.map_id = options.map_id;
      k.robot_id = options.robot_id;
      k.keyframe_id = ++keyframe_id;
      k.stamp_ns = stamp;
      k.pose = robot;
      plan.samples.emplace_back(std::move(k));
      ++plan.keyframes;
      last_keyframe = position;
    }

    core::Scan scan;
    scan.map_id = options.map_id;
    scan.robot_id = options.robot_id;
    scan.scan_id = ++taken;
    scan.keyframe_id = keyframe ? keyframe_id : 0;
    scan.stamp_ns = stamp;
    scan.pose = core::Pose::Planar(line.x + laser_offset * std::cos(line.theta),
                                   line.y + laser_offset * std::sin(line.theta), line.theta);
    scan.angle_min_rad = static_cast<float>(geometry.angle_min_rad);
    scan.angle_increment_rad = static_cast<float>(geometry.angle_increment_rad);
    scan.range_max_m = static_cast<float>(geometry.range_max_m);
    const float range_max = scan.range_max_m;
    scan.ranges_m.reserve(line.ranges_m.size());
    scan.qualities.reserve(line.ranges_m.size());
    for (const float r : line.ranges_m) {
      const bool no_return = r >= range_max;
      plan.no_return_beams += no_return ? 1 : 0;
      scan.ranges_m.push_back(no_return ? range_max : r);
      scan.qualities.push_back(no_return ? 0.f : options.return_quality);
    }
    plan.samples.emplace_back(std::move(scan));
  }
  plan.scans = taken;
  if (taken == 0) {
    return InvalidArgument("no scan to replay: the log holds " + std::to_string(log.scans.size()) +
                           " laser lines, " + std::to_string(log.errors.size()) + " malformed, and --first-scan is " +
                           std::to_string(options.first_scan));
  }
  return plan;
}

}  // namespace placegraph::replay
