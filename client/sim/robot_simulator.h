// One simulated robot driving its tour: it turns in place toward each path segment and
// moves along it, emitting a keyframe every 0.5 m or 15°. FleetSimulator runs one per robot.
#ifndef PLACEGRAPH_CLIENT_SIM_ROBOT_SIMULATOR_H_
#define PLACEGRAPH_CLIENT_SIM_ROBOT_SIMULATOR_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "client/sim/tour_planner.h"
#include "client/sim/visibility.h"
#include "client/sim/world.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct RobotOptions {
  std::string map_id = "sim";          // copied into every keyframe
  int64_t start_stamp_ns = 0;          // simulated clock at the start of every tour
  double step_m = 0.05;                // translation per simulation tick
  double turn_step_deg = 5.0;          // rotation per tick when turning in place
  double linear_speed_mps = 0.5;       // clock advance per metre driven
  double angular_speed_dps = 45.0;     // clock advance per degree turned
  double keyframe_distance_m = 0.5;    // a keyframe once this far from the last one
  double keyframe_angle_deg = 15.0;    // ... or once turned this much from the last one
  bool attach_descriptors = false;     // fill Keyframe::descriptors (32 bytes per landmark)
  double truth_search_radius_m = 0.5;  // a pose on an unlabelled cell takes the nearest label this close

  // Names the broken rule: every step, speed and threshold > 0, radius >= 0.
  Status Validate() const;
};

// A keyframe and what the simulator knows about it that a robot would not send.
struct SimulatedKeyframe {
  core::Keyframe keyframe;
  uint32_t true_room_label = 0;  // ground-truth room of the pose (0: none)
};

class RobotSimulator {
 public:
  // Keeps references to `world` and `visibility`, which must outlive it. Options must be valid.
  RobotSimulator(std::string robot_id, const Tour& tour, const World& world, const VisibilityIndex& visibility,
                 const RobotOptions& options);

  // Drives until the next keyframe and returns it; the first is the start pose. nullopt
  // once the tour is finished. Keyframe ids count 1, 2, 3, ...
  std::optional<SimulatedKeyframe> Next();

  const std::string& robot_id() const { return robot_id_; }

 private:
  // One tick: turn toward the current segment or move along it. False when finished.
  bool Tick();
  SimulatedKeyframe Emit();

  std::string robot_id_;
  std::vector<Eigen::Vector2d> path_;
  const World& world_;
  const VisibilityIndex& visibility_;
  RobotOptions options_;

  size_t segment_ = 0;  // driving from path_[segment_] to path_[segment_ + 1]
  Eigen::Vector2d position_ = Eigen::Vector2d::Zero();
  double yaw_ = 0.0;
  int64_t clock_ns_ = 0;
  uint64_t keyframes_ = 0;
  Eigen::Vector2d last_position_ = Eigen::Vector2d::Zero();
  double last_yaw_ = 0.0;
};

// The smallest angle from a to b, in (-pi, pi].
double AngleDifference(double from, double to);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_ROBOT_SIMULATOR_H_
