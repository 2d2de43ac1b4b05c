#include "client/eval/eval_run.h"

#include "client/sim/fleet_simulator.h"

namespace placegraph::eval {

Status RunOptions::Validate() const {
  if (robots < 1) return InvalidArgument("run: robots must be at least 1, got " + std::to_string(robots));
  if (map_id.empty()) return InvalidArgument("run: map id must not be empty");
  return Status::Ok();
}

Result<sim::World> LoadPlanWorld(const PlanFiles& plan, uint64_t seed) {
  if (!(plan.resolution > 0.0)) {
    return InvalidArgument("resolution must be > 0 m per pixel, got " + std::to_string(plan.resolution));
  }
  sim::LandmarkOptions landmarks;
  landmarks.seed = seed;
  return sim::LoadFloorPlanWorld(plan.floorplan, landmarks, plan.ground_truth, plan.resolution);
}

Result<EvalRun> SimulateEvalRun(const sim::World& world, const RunOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  sim::FleetOptions fleet_options;
  fleet_options.tour.num_robots = options.robots;
  fleet_options.tour.seed = options.seed;
  fleet_options.robot.map_id = options.map_id;
  auto fleet = sim::FleetSimulator::Create(world, fleet_options);
  if (!fleet.ok()) return fleet.status();

  EvalRun run;
  run.world_name = world.name;
  run.map_id = options.map_id;
  run.robots = static_cast<size_t>(options.robots);
  while (auto next = fleet->Next()) {
    const core::KeyframeRef ref{next->keyframe.robot_id, next->keyframe.keyframe_id};
    run.true_rooms[ref] = next->true_room_label;
    run.keyframe_order.push_back(ref);
    run.samples.emplace_back(std::move(next->keyframe));
  }
  return run;
}

const core::Keyframe* KeyframeOf(const RunSample& sample) { return std::get_if<core::Keyframe>(&sample); }

}  // namespace placegraph::eval
