#include "client/sim/robot_simulator.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kTolerance = 1e-9;

int64_t Nanoseconds(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e9)); }

}  // namespace

double AngleDifference(double from, double to) {
  double d = std::remainder(to - from, 2.0 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  return d;
}

Status RobotOptions::Validate() const {
  for (const auto& [value, name] : {std::pair{step_m, "step_m"}, std::pair{turn_step_deg, "turn_step_deg"},
                                    std::pair{linear_speed_mps, "linear_speed_mps"},
                                    std::pair{angular_speed_dps, "angular_speed_dps"},
                                    std::pair{keyframe_distance_m, "keyframe_distance_m"},
                                    std::pair{keyframe_angle_deg, "keyframe_angle_deg"}}) {
    if (!(value > 0.0)) return InvalidArgument(std::string(name) + " must be > 0");
  }
  if (!(truth_search_radius_m >= 0.0)) return InvalidArgument("truth_search_radius_m must be >= 0");
  return Status::Ok();
}

RobotSimulator::RobotSimulator(std::string robot_id, const Tour& tour, const World& world,
                               const VisibilityIndex& visibility, const RobotOptions& options)
    : robot_id_(std::move(robot_id)), world_(world), visibility_(visibility), options_(options) {
  assert(options.Validate().ok());
  // Zero-length segments have no heading; drop repeated points.
  for (const Eigen::Vector2d& p : tour.path) {
    if (path_.empty() || (p - path_.back()).norm() > kTolerance) path_.push_back(p);
  }
  if (path_.empty()) path_.push_back(tour.start);
  position_ = path_.front();
  if (path_.size() > 1) {
    const Eigen::Vector2d d = path_[1] - path_[0];
    yaw_ = std::atan2(d.y(), d.x());
  }
}

bool RobotSimulator::Tick() {
  if (segment_ + 1 >= path_.size()) return false;
  const Eigen::Vector2d target = path_[segment_ + 1];
  const Eigen::Vector2d direction = target - path_[segment_];
  const double heading = std::atan2(direction.y(), direction.x());
  const double turn = AngleDifference(yaw_, heading);
  const double max_turn = options_.turn_step_deg * kDegree;
  if (std::abs(turn) > kTolerance) {
    // Turn in place first, so the heading always follows the path direction.
    const double step = std::clamp(turn, -max_turn, max_turn);
    yaw_ = std::abs(turn) <= max_turn ? heading : yaw_ + step;
    clock_ns_ += Nanoseconds(std::abs(step) / (options_.angular_speed_dps * kDegree));
    return true;
  }
  const Eigen::Vector2d to_target = target - position_;
  const double remaining = to_target.norm();
  const double step = std::min(options_.step_m, remaining);
  if (step >= remaining - kTolerance) {
    position_ = target;
    ++segment_;
  } else {
    position_ += to_target * (step / remaining);
  }
  clock_ns_ += Nanoseconds(step / options_.linear_speed_mps);
  return true;
}

std::optional<SimulatedKeyframe> RobotSimulator::Next() {
  if (keyframes_ == 0) return Emit();
  while (Tick()) {
    const bool moved = (position_ - last_position_).norm() >= options_.keyframe_distance_m - kTolerance;
    const bool turned = std::abs(AngleDifference(last_yaw_, yaw_)) >= options_.keyframe_angle_deg * kDegree - kTolerance;
    if (moved || turned) return Emit();
  }
  return std::nullopt;
}

SimulatedKeyframe RobotSimulator::Emit() {
  SimulatedKeyframe out;
  core::Keyframe& kf = out.keyframe;
  kf.map_id = options_.map_id;
  kf.robot_id = robot_id_;
  kf.keyframe_id = ++keyframes_;
  kf.stamp_ns = options_.start_stamp_ns + clock_ns_;
  kf.pose = core::Pose::Planar(position_.x(), position_.y(), yaw_);
  kf.tracking = core::TrackingState::kOk;
  kf.landmark_ids = visibility_.Visible(position_);
  if (options_.attach_descriptors) {
    kf.descriptors.reserve(kf.landmark_ids.size() * core::kDescriptorBytes);
    for (const uint64_t id : kf.landmark_ids) {
      const auto& d = world_.landmarks[id - 1].descriptor;
      kf.descriptors.insert(kf.descriptors.end(), d.begin(), d.end());
    }
  }
  const int radius_cells = static_cast<int>(options_.truth_search_radius_m / world_.grid.resolution());
  out.true_room_label = world_.labels.NearestLabel(world_.grid.WorldToCell(position_), radius_cells);
  last_position_ = position_;
  last_yaw_ = yaw_;
  return out;
}

}  // namespace placegraph::sim
