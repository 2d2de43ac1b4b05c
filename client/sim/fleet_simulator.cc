#include "client/sim/fleet_simulator.h"

#include <map>
#include <string>

namespace placegraph::sim {

Status FleetOptions::Validate() const {
  if (Status s = tour.Validate(); !s.ok()) return s;
  if (Status s = robot.Validate(); !s.ok()) return s;
  return visibility.Validate();
}

Result<FleetSimulator> FleetSimulator::Create(const World& world, const FleetOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  Result<TourPlan> plan = PlanTours(world, options.tour);
  if (!plan.ok()) return plan.status();
  FleetSimulator fleet;
  fleet.plan_ = std::move(plan).value();
  fleet.visibility_ = std::make_unique<VisibilityIndex>(world.grid, world.landmarks, options.visibility);
  for (size_t i = 0; i < fleet.plan_.tours.size(); ++i) {
    fleet.robots_.emplace_back("robot-" + std::to_string(i + 1), fleet.plan_.tours[i], world, *fleet.visibility_,
                               options.robot);
  }
  for (RobotSimulator& robot : fleet.robots_) fleet.pending_.push_back(robot.Next());
  return fleet;
}

std::optional<SimulatedKeyframe> FleetSimulator::Next() {
  std::optional<size_t> best;
  for (size_t i = 0; i < pending_.size(); ++i) {
    if (pending_[i] && (!best || pending_[i]->keyframe.stamp_ns < pending_[*best]->keyframe.stamp_ns)) best = i;
  }
  if (!best) return std::nullopt;
  std::optional<SimulatedKeyframe> out = std::move(pending_[*best]);
  pending_[*best] = robots_[*best].Next();
  return out;
}

Result<std::vector<std::vector<SimulatedKeyframe>>> SimulateFleet(const World& world, const FleetOptions& options) {
  Result<FleetSimulator> fleet = FleetSimulator::Create(world, options);
  if (!fleet.ok()) return fleet.status();
  std::vector<std::vector<SimulatedKeyframe>> out(fleet->plan().tours.size());
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < out.size(); ++i) index["robot-" + std::to_string(i + 1)] = i;
  while (std::optional<SimulatedKeyframe> kf = fleet->Next()) {
    out[index.at(kf->keyframe.robot_id)].push_back(std::move(*kf));
  }
  return out;
}

}  // namespace placegraph::sim
