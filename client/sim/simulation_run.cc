#include "client/sim/simulation_run.h"

#include <algorithm>
#include <deque>
#include <map>
#include <numbers>

#include "client/sim/laser_scanner.h"
#include "client/sim/loop_closure_detector.h"
#include "client/sim/object_detector.h"
#include "client/sim/rng.h"
#include "client/sim/slam_error_model.h"

namespace placegraph::sim {
namespace {

// One stream per concern and robot, so switching one sensor off leaves the others' numbers alone.
enum Stream : uint64_t { kPoseError = 21, kDropout, kBits, kLost, kDetections, kDelay, kScans, kLoops };

struct DelayedDetections {
  uint64_t due = 0;  // published with this keyframe (count of published keyframes)
  core::DetectionSet set;
};

// Everything one robot carries between its keyframes.
struct RobotState {
  RobotState(const SimulationOptions& options, const Rng& root, size_t index)
      : dropout(root.Fork(kDropout).Fork(index)),
        bits(root.Fork(kBits).Fork(index)),
        lost_rng(root.Fork(kLost).Fork(index)),
        detections(root.Fork(kDetections).Fork(index)),
        delay(root.Fork(kDelay).Fork(index)),
        scans(root.Fork(kScans).Fork(index)),
        loops(root.Fork(kLoops).Fork(index)),
        pose_error(options.slam, root.Fork(kPoseError).Fork(index)) {}

  Rng dropout, bits, lost_rng, detections, delay, scans, loops;
  PoseErrorModel pose_error;
  uint64_t published = 0;  // keyframes published so far (their ids are 1..published)
  uint64_t scan_id = 0;
  bool started = false;
  Eigen::Vector2d last_true_position = Eigen::Vector2d::Zero();
  double driven_since_estimate = 0.0;
  double lost_remaining_m = 0.0;  // > 0 while tracking is lost
  bool relocalized = false;       // the next published keyframe is the first after a loss
  int64_t last_stamp = 0;
  std::deque<DelayedDetections> pending;  // by due, then keyframe id
};

void FlushDetections(RobotState& state, RobotRun& run, bool everything) {
  while (!state.pending.empty() && (everything || state.pending.front().due <= state.published)) {
    run.events.push_back({state.last_stamp, std::move(state.pending.front().set)});
    state.pending.pop_front();
  }
}

GroundTruth MakeTruth(const World& world, const WorldSemantics& semantics, const TourPlan& plan) {
  GroundTruth truth;
  for (size_t i = 0; i < world.rooms.size(); ++i) {
    truth.rooms.push_back({world.rooms[i].label, world.rooms[i].name, semantics.categories[i],
                           semantics.shapes[i].area_m2, semantics.shapes[i].centroid});
  }
  for (size_t i = 0; i < semantics.objects.size(); ++i) {
    const PlacedObject& o = semantics.objects[i];
    truth.objects.push_back({static_cast<uint32_t>(i + 1), o.class_id, o.position, o.room_label});
  }
  truth.junctions = world.junctions;
  truth.unreachable_rooms = plan.unreachable_rooms;
  truth.grid = world.grid;
  truth.labels = world.labels;
  return truth;
}

}  // namespace

Result<SimulationRun> SimulateRun(const World& world, const SimulationOptions& options_in) {
  if (Status s = options_in.Validate(); !s.ok()) return s;
  SimulationOptions options = options_in;
  options.fleet.tour.seed = options.seed;
  const Rng root(options.seed);

  const WorldSemantics semantics = MakeWorldSemantics(world, options.semantics, options.seed);
  Result<FleetSimulator> fleet = FleetSimulator::Create(world, options.fleet);
  if (!fleet.ok()) return fleet.status();
  const ObjectDetector detector(world.grid, semantics.objects, options.detections);
  const LaserScanner scanner(world.grid, options.scans);
  LoopClosureDetector loops(options.loop_closures);
  std::vector<uint32_t> corridors;
  for (size_t i = 0; i < semantics.categories.size(); ++i) {
    if (semantics.categories[i] == RoomCategory::kCorridor) corridors.push_back(static_cast<uint32_t>(i + 1));
  }
  const JunctionTruth junctions(world.grid, world.labels, corridors, options.junction_truth);

  SimulationRun run;
  run.world_name = world.name;
  run.map_id = options.fleet.robot.map_id;
  run.seed = options.seed;
  std::map<std::string, size_t> index;
  std::vector<RobotState> states;
  for (size_t i = 0; i < fleet->plan().tours.size(); ++i) {
    run.robots.push_back({"robot-" + std::to_string(i + 1), {}, {}});
    index[run.robots.back().robot_id] = i;
    states.emplace_back(options, root, i);
  }

  while (std::optional<SimulatedKeyframe> simulated = fleet->Next()) {
    const size_t r = index.at(simulated->keyframe.robot_id);
    RobotState& state = states[r];
    RobotRun& robot = run.robots[r];
    const core::Pose true_pose = simulated->keyframe.pose;
    const Eigen::Vector2d position = true_pose.translation.head<2>();
    const double yaw = true_pose.yaw();
    const double driven = state.started ? (position - state.last_true_position).norm() : 0.0;
    state.started = true;
    state.last_true_position = position;
    state.driven_since_estimate += driven;
    if (state.lost_remaining_m > 0.0) {
      // Tracking lost: SLAM makes no keyframe until the robot has driven far enough.
      state.lost_remaining_m -= driven;
      if (state.lost_remaining_m > 0.0) continue;
      state.lost_remaining_m = 0.0;
      state.relocalized = true;
      state.pose_error.Reset();
    }

    core::Keyframe kf = std::move(simulated->keyframe);
    kf.keyframe_id = ++state.published;
    kf.pose = state.pose_error.Estimate(true_pose, state.driven_since_estimate);
    state.driven_since_estimate = 0.0;
    kf.tracking = state.relocalized ? core::TrackingState::kRelocalized : core::TrackingState::kOk;
    state.relocalized = false;
    kf.landmark_ids = DropLandmarks(kf.landmark_ids, options.slam.landmark_dropout, state.dropout);
    if (options.fleet.robot.attach_descriptors) {
      kf.descriptors.clear();
      for (const uint64_t id : kf.landmark_ids) {
        const auto& d = world.landmarks[id - 1].descriptor;
        kf.descriptors.insert(kf.descriptors.end(), d.begin(), d.end());
      }
      FlipDescriptorBits(kf.descriptors, options.slam.descriptor_bit_flip, state.bits);
    }
    state.last_stamp = kf.stamp_ns;

    KeyframeTruth truth;
    truth.keyframe_id = kf.keyframe_id;
    truth.true_pose = true_pose;
    truth.room_label = simulated->true_room_label;
    truth.junction = junctions.At(truth.room_label, position);

    const core::Pose estimate = kf.pose;
    const uint64_t keyframe_id = kf.keyframe_id;
    const int64_t stamp = kf.stamp_ns;
    robot.events.push_back({stamp, std::move(kf)});

    if (options.scans.enabled) {
      LaserReadings readings = scanner.Scan(position, yaw, state.scans);
      core::Scan scan;
      scan.map_id = run.map_id;
      scan.robot_id = robot.robot_id;
      scan.scan_id = ++state.scan_id;
      scan.keyframe_id = keyframe_id;
      scan.stamp_ns = stamp;
      scan.pose = estimate;
      scan.angle_min_rad = static_cast<float>(options.scans.angle_min_deg * std::numbers::pi / 180.0);
      scan.angle_increment_rad = static_cast<float>(options.scans.angle_increment_deg * std::numbers::pi / 180.0);
      scan.range_max_m = static_cast<float>(options.scans.range_max_m);
      scan.ranges_m = std::move(readings.ranges_m);
      scan.qualities = std::move(readings.qualities);
      robot.events.push_back({stamp, std::move(scan)});
    }

    if (options.detections.enabled) {
      DetectorOutput out = detector.Detect(position, yaw, state.detections);
      truth.detection_object_ids = std::move(out.object_ids);
      DelayedDetections delayed;
      const int jitter = options.detections.delay_jitter_keyframes > 0
                             ? static_cast<int>(state.delay.UniformInt(0, options.detections.delay_jitter_keyframes))
                             : 0;
      delayed.due = keyframe_id + static_cast<uint64_t>(options.detections.delay_keyframes + jitter);
      delayed.set = {run.map_id, robot.robot_id, keyframe_id, stamp, std::move(out.detections)};
      // The queue stays ordered by due, then keyframe id (upper_bound keeps equal dues in arrival order).
      auto at = std::upper_bound(state.pending.begin(), state.pending.end(), delayed.due,
                                 [](uint64_t due, const DelayedDetections& d) { return due < d.due; });
      state.pending.insert(at, std::move(delayed));
    }
    FlushDetections(state, robot, false);

    if (options.loop_closures.enabled) {
      if (auto match = loops.Observe(r, keyframe_id, truth.room_label, true_pose, state.loops)) {
        core::LoopClosure closure;
        closure.map_id = run.map_id;
        closure.robot_id = robot.robot_id;
        closure.keyframe_id = keyframe_id;
        closure.matched_robot_id = run.robots[match->robot].robot_id;
        closure.matched_keyframe_id = match->keyframe_id;
        closure.relative_pose = RelativePose(match->true_pose, true_pose);
        closure.score = static_cast<float>(state.loops.Uniform(options.loop_closures.score_min, 1.0));
        robot.events.push_back({stamp, std::move(closure)});
        if (options.slam.loop_closure_resets_drift) state.pose_error.Reset();
      }
    }
    robot.keyframes.push_back(std::move(truth));

    if (state.lost_rng.Bernoulli(options.slam.lost_probability)) {
      state.lost_remaining_m = state.lost_rng.Uniform(options.slam.lost_min_distance_m, options.slam.lost_max_distance_m);
      // A zero-length episode still costs the next keyframe.
      if (state.lost_remaining_m <= 0.0) state.lost_remaining_m = 1e-9;
    }
  }
  for (size_t r = 0; r < states.size(); ++r) FlushDetections(states[r], run.robots[r], true);
  run.truth = MakeTruth(world, semantics, fleet->plan());
  return run;
}

std::vector<EventRef> FleetOrder(const SimulationRun& run) {
  std::vector<EventRef> order;
  for (size_t r = 0; r < run.robots.size(); ++r) {
    for (size_t e = 0; e < run.robots[r].events.size(); ++e) order.push_back({r, e});
  }
  std::stable_sort(order.begin(), order.end(), [&](const EventRef& a, const EventRef& b) {
    const int64_t ta = run.robots[a.robot].events[a.event].publish_ns;
    const int64_t tb = run.robots[b.robot].events[b.event].publish_ns;
    return ta != tb ? ta < tb : a.robot < b.robot;
  });
  return order;
}

}  // namespace placegraph::sim
