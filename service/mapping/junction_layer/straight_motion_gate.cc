#include "service/mapping/junction_layer/straight_motion_gate.h"

#include <cmath>
#include <numbers>

#include "service/mapping/junction_layer/heading.h"

namespace placegraph::mapping::junction_layer {

Status StraightMotionGateOptions::Validate() const {
  if (!(window_m > 0)) return InvalidArgument("window_m must be > 0");
  if (!(max_heading_change_deg > 0 && max_heading_change_deg < 180)) {
    return InvalidArgument("max_heading_change_deg must be in (0, 180)");
  }
  return Status::Ok();
}

const options::OptionTable<StraightMotionGateOptions>& StraightMotionGateOptionTable() {
  using O = StraightMotionGateOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("window_m", &O::window_m, "the heading is compared over the robot's last this many metres of travel"),
      Field("max_heading_change_deg", &O::max_heading_change_deg,
            "§3.1: no classification while the heading changed more within the window"),
  };
  return table;
}

StraightMotionGate::StraightMotionGate(const StraightMotionGateOptions& options) : options_(options) {}

bool StraightMotionGate::Add(const Eigen::Vector2d& position, double yaw) {
  if (!window_.empty()) odometer_m_ += (position - last_position_).norm();
  last_position_ = position;
  window_.push_back({yaw, odometer_m_});
  // Keep one pose at least window_m back (the window's far end), drop the older ones.
  while (window_.size() > 2 && odometer_m_ - window_[1].odometer_m >= options_.window_m) window_.pop_front();
  if (window_.size() < 2) return false;
  const double limit = options_.max_heading_change_deg * std::numbers::pi / 180.0;
  for (const Sample& s : window_) {
    if (std::abs(HeadingDifference(yaw, s.yaw)) > limit) return false;
  }
  return true;
}

}  // namespace placegraph::mapping::junction_layer
