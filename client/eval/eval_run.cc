#include "client/eval/eval_run.h"

#include "client/sim/run_category_vectors.h"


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
  sim::SimulationOptions simulation = options.simulation;
  simulation.seed = options.seed;
  simulation.fleet.tour.num_robots = options.robots;
  simulation.fleet.robot.map_id = options.map_id;
  auto simulated = sim::SimulateRun(world, simulation);
  if (!simulated.ok()) return simulated.status();
  if (!options.category_vectors) return ToEvalRun(std::move(simulated).value());
  auto vectors = sim::DrawRunCategoryVectors(*simulated, core::DefaultPlaceCategories(), *options.category_vectors,
                                             options.seed);
  if (!vectors.ok()) return vectors.status();
  EvalRun run = ToEvalRun(std::move(simulated).value());
  // Each vector right after its keyframe, as a robot whose classifier looks at the keyframe's image.
  std::vector<RunSample> samples;
  samples.reserve(run.samples.size() + vectors->vectors.size());
  for (RunSample& sample : run.samples) {
    const core::Keyframe* k = KeyframeOf(sample);
    auto vector = k ? vectors->vectors.find({k->robot_id, k->keyframe_id}) : vectors->vectors.end();
    samples.push_back(std::move(sample));
    if (vector != vectors->vectors.end()) samples.push_back(vector->second);
  }
  run.samples = std::move(samples);
  run.true_categories = std::move(vectors->truth);
  return run;
}

EvalRun ToEvalRun(sim::SimulationRun simulated) {
  EvalRun run;
  run.world_name = simulated.world_name;
  run.map_id = simulated.map_id;
  run.robots = simulated.robots.size();
  for (const sim::RoomTruth& room : simulated.truth.rooms) {
    run.room_categories[room.label] = std::string(sim::RoomCategoryName(room.category));
  }
  for (const sim::RobotRun& robot : simulated.robots) {
    for (const sim::KeyframeTruth& truth : robot.keyframes) {
      run.true_rooms[{robot.robot_id, truth.keyframe_id}] = truth.room_label;
      run.true_positions.push_back(truth.true_pose.translation.head<2>());
    }
  }
  for (const sim::EventRef& ref : sim::FleetOrder(simulated)) {
    sim::SimulationEvent& event = simulated.robots[ref.robot].events[ref.event];
    if (const core::Keyframe* k = event.keyframe()) run.keyframe_order.push_back({k->robot_id, k->keyframe_id});
    std::visit([&run](auto&& message) { run.samples.emplace_back(std::move(message)); }, std::move(event.message));
  }
  return run;
}

const core::Keyframe* KeyframeOf(const RunSample& sample) { return std::get_if<core::Keyframe>(&sample); }

}  // namespace placegraph::eval
