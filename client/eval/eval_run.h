// A simulated fleet run as placegraph-eval replays it: the samples robots would send, in order,
// and the ground truth the mapping never sees. The offline and the daemon paths both consume it.
#ifndef PLACEGRAPH_CLIENT_EVAL_EVAL_RUN_H_
#define PLACEGRAPH_CLIENT_EVAL_EVAL_RUN_H_

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "client/sim/category_vectors.h"
#include "client/sim/simulation_options.h"
#include "client/sim/simulation_run.h"
#include "client/sim/world.h"
#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"
#include "service/core/status.h"

namespace placegraph::eval {

// One input sample, as a robot publishes it (the simulator's SimulationEvent::Message).
using RunSample = std::variant<core::Keyframe, core::DetectionSet, core::Scan, core::LoopClosure, core::CategoryVector>;

struct EvalRun {
  std::string world_name;
  std::string map_id;
  std::vector<RunSample> samples;  // sim::FleetOrder: by publish time, ties to the lower robot
  std::map<core::KeyframeRef, uint32_t> true_rooms;  // ground-truth room per keyframe (0: none)
  std::map<uint32_t, std::string> room_categories;   // ground-truth category name per room label
  std::vector<core::KeyframeRef> keyframe_order;     // every keyframe, in sample order
  std::vector<Eigen::Vector2d> true_positions;       // where each keyframe really was, robot by robot
  size_t robots = 0;
  // With RunOptions::category_vectors: each vector's true category, as an index in the default list.
  std::map<core::KeyframeRef, size_t> true_categories;
};

struct RunOptions {
  int robots = 3;                // robots in the fleet, "robot-1".."robot-N"
  uint64_t seed = 1;             // every random choice of the run (sim::SimulationOptions::seed)
  std::string map_id = "eval";   // copied into every sample
  // The simulator's sensor and SLAM models at their defaults; robots, seed and map id above win.
  sim::SimulationOptions simulation;
  // Set: each robot also sends a simulated scene classifier's vector (over the default category
  // list) right after each keyframe in a room (sim::DrawRunCategoryVectors).
  std::optional<sim::CategoryVectorOptions> category_vectors;
  Status Validate() const;       // robots >= 1, map id not empty
};

// A floor plan and its ground-truth image (grid_io.h and room_labels.h rules).
struct PlanFiles {
  std::filesystem::path floorplan;
  std::filesystem::path ground_truth;
  double resolution = 0.05;  // metres per pixel
};

// The plan's world with landmarks drawn from `seed`. Errors: the loader's (missing or unreadable
// file, images of different sizes), INVALID_ARGUMENT for a resolution <= 0.
Result<sim::World> LoadPlanWorld(const PlanFiles& plan, uint64_t seed);

// Runs the fleet in `world` (sim::SimulateRun) and lays its events out in the fleet's order.
// Errors: invalid options, the simulator's (no free space, ...).
Result<EvalRun> SimulateEvalRun(const sim::World& world, const RunOptions& options);

// Lays a simulated run out for replay: its events in sim::FleetOrder, each keyframe's true room.
EvalRun ToEvalRun(sim::SimulationRun run);

// The keyframe held by a sample, or nullptr for other kinds.
const core::Keyframe* KeyframeOf(const RunSample& sample);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_EVAL_RUN_H_
