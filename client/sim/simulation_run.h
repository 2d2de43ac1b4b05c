// One whole simulated run in memory: per robot the ordered stream of what it publishes
// (keyframes, detections, scans, loop closures) plus the ground truth. placegraph-sim, the
// run file and the evaluation harness (placegraph-eval, in-process) all start from SimulateRun.
#ifndef PLACEGRAPH_CLIENT_SIM_SIMULATION_RUN_H_
#define PLACEGRAPH_CLIENT_SIM_SIMULATION_RUN_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "client/sim/building_generator.h"
#include "client/sim/occupancy_grid.h"
#include "client/sim/room_category.h"
#include "client/sim/room_labels.h"
#include "client/sim/simulation_options.h"
#include "client/sim/world.h"
#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::sim {

// One message a robot publishes, at simulated time `publish_ns` (a late DetectionSet keeps
// its keyframe's stamp_ns but is published with a later keyframe).
struct SimulationEvent {
  using Message = std::variant<core::Keyframe, core::DetectionSet, core::Scan, core::LoopClosure>;
  int64_t publish_ns = 0;
  Message message;

  const core::Keyframe* keyframe() const { return std::get_if<core::Keyframe>(&message); }
  const core::DetectionSet* detections() const { return std::get_if<core::DetectionSet>(&message); }
  const core::Scan* scan() const { return std::get_if<core::Scan>(&message); }
  const core::LoopClosure* loop_closure() const { return std::get_if<core::LoopClosure>(&message); }
};

// What the simulator knows about one published keyframe that the robot does not send.
struct KeyframeTruth {
  uint64_t keyframe_id = 0;     // the published keyframe's id
  core::Pose true_pose;         // where the robot really was (the keyframe carries the SLAM estimate)
  uint32_t room_label = 0;      // ground-truth room (label image value; 0: none nearby)
  core::JunctionType junction = core::JunctionType::kNone;  // corridor outlets around the true pose
  // Per detection of this keyframe's DetectionSet, in its order: the true object id, or 0
  // for a false positive.
  std::vector<uint32_t> detection_object_ids;
};

struct RobotRun {
  std::string robot_id;                 // "robot-1", ...
  std::vector<SimulationEvent> events;  // in publish order
  std::vector<KeyframeTruth> keyframes;  // one per published keyframe, in keyframe id order
};

struct RoomTruth {
  uint32_t label = 0;                   // value in GroundTruth::labels, 1..N
  std::string name;                     // from the world ("room-3", "corridor", ...)
  RoomCategory category = RoomCategory::kOffice;
  double area_m2 = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // mean of the room's cells, world metres
};

struct ObjectTruth {
  uint32_t object_id = 0;               // 1..N
  uint16_t class_id = 0;                // COCO-80 index (coco_classes.h)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // world metres, on a free cell
  uint32_t room_label = 0;              // room it stands in
};

struct GroundTruth {
  std::vector<RoomTruth> rooms;                  // rooms[i].label == i + 1
  std::vector<ObjectTruth> objects;              // objects[i].object_id == i + 1
  std::vector<GeneratedJunction> junctions;      // the generator's junctions; empty for loaded maps
  std::vector<uint32_t> unreachable_rooms;       // labels no robot could reach
  OccupancyGrid grid;                            // the world's grid, so a replay can draw it
  RoomLabelImage labels;                         // the world's room labels
};

struct SimulationRun {
  std::string world_name;
  std::string map_id;
  uint64_t seed = 0;
  std::vector<RobotRun> robots;  // robot i at [i]
  GroundTruth truth;
};

// Simulates the whole fleet in `world`. Same world and options give an identical run (and a
// byte-identical run file). INVALID_ARGUMENT naming the broken option, FAILED_PRECONDITION
// when no robot fits anywhere in the world.
Result<SimulationRun> SimulateRun(const World& world, const SimulationOptions& options);

// Where one event sits in a run.
struct EventRef {
  size_t robot = 0;  // index into SimulationRun::robots
  size_t event = 0;  // index into RobotRun::events
};

// Every event of the fleet in one order: by publish_ns, ties by robot index, then by each
// robot's own order (which it always keeps). Offline replays and placegraph-sim both use it.
std::vector<EventRef> FleetOrder(const SimulationRun& run);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_SIMULATION_RUN_H_
