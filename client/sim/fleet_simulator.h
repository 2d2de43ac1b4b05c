// A fleet of simulated robots in one world, producing their keyframes in stamp order.
// placegraph-sim's main publishes them; tests and evaluation read them directly.
#ifndef PLACEGRAPH_CLIENT_SIM_FLEET_SIMULATOR_H_
#define PLACEGRAPH_CLIENT_SIM_FLEET_SIMULATOR_H_

#include <memory>
#include <optional>
#include <vector>

#include "client/sim/robot_simulator.h"
#include "client/sim/tour_planner.h"
#include "client/sim/visibility.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct FleetOptions {
  TourOptions tour;              // robot count, seed, radius
  RobotOptions robot;            // motion, keyframe spacing, map id, clock
  VisibilityOptions visibility;  // camera range

  // The first broken rule of any part.
  Status Validate() const;
};

class FleetSimulator {
 public:
  // Plans the tours. The world must outlive the simulator. Errors from PlanTours or
  // INVALID_ARGUMENT for invalid options.
  static Result<FleetSimulator> Create(const World& world, const FleetOptions& options);

  // The fleet's next keyframe: the smallest stamp among the robots' next ones (ties to the
  // lower robot number). nullopt once every tour is done. Robots are "robot-1".."robot-N".
  std::optional<SimulatedKeyframe> Next();

  const TourPlan& plan() const { return plan_; }

 private:
  FleetSimulator() = default;

  TourPlan plan_;
  std::unique_ptr<VisibilityIndex> visibility_;  // on the heap: robots point at it across moves
  std::vector<RobotSimulator> robots_;
  std::vector<std::optional<SimulatedKeyframe>> pending_;  // each robot's next keyframe
};

// Runs a whole fleet; result[i] is robot i's keyframes in order.
Result<std::vector<std::vector<SimulatedKeyframe>>> SimulateFleet(const World& world, const FleetOptions& options);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_FLEET_SIMULATOR_H_
