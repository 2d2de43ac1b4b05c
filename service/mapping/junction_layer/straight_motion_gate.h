// Whether a robot moves roughly straight: the laser paper suspends classification while the robot
// turns (lidar-signature-node-classification §3.1). The junction layer keeps one per robot.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_STRAIGHT_MOTION_GATE_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_STRAIGHT_MOTION_GATE_H_

#include <deque>

#include <Eigen/Core>

#include "service/core/status.h"
#include "service/options/option_table.h"

namespace placegraph::mapping::junction_layer {

struct StraightMotionGateOptions {
  double window_m = 1.5;  // the recent window: the poses of the robot's last this many metres of travel
  // §3.1: classification is suspended while the heading changed more than this within the window
  double max_heading_change_deg = 20.0;

  // Names the broken rule: window_m > 0, max_heading_change_deg in (0, 180).
  Status Validate() const;
  bool operator==(const StraightMotionGateOptions&) const = default;
};
const options::OptionTable<StraightMotionGateOptions>& StraightMotionGateOptionTable();

class StraightMotionGate {
 public:
  explicit StraightMotionGate(const StraightMotionGateOptions& options);  // options must be valid

  // Takes the robot's next pose (in its scans' order) and says whether the robot moved roughly
  // straight up to it: its heading differs from the heading of every pose of the window by at most
  // max_heading_change_deg. The window spans the poses within window_m of travel back plus the
  // first one beyond, so a robot turning on the spot (no travel) stays gated out until it has
  // driven window_m straight. The first pose has no window: false.
  bool Add(const Eigen::Vector2d& position, double yaw);

 private:
  struct Sample {
    double yaw = 0;
    double odometer_m = 0;  // travel up to it
  };
  StraightMotionGateOptions options_;
  std::deque<Sample> window_;
  Eigen::Vector2d last_position_ = Eigen::Vector2d::Zero();
  double odometer_m_ = 0;
};

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_STRAIGHT_MOTION_GATE_H_
