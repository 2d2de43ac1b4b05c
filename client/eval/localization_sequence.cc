#include "client/eval/localization_sequence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "client/sim/laser_scanner.h"
#include "client/sim/object_detector.h"
#include "client/sim/slam_error_model.h"

namespace placegraph::eval {
namespace {

double Wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

double Heading(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return std::atan2(d.y(), d.x());
}

// A segment's frame: origin where it began, axis towards its end node; d_n along, d_e to the left.
struct SegmentFrameAxes {
  Eigen::Vector2d origin, axis;
  std::pair<double, double> Place(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d v = p - origin;
    return {v.dot(axis), axis.x() * v.y() - axis.y() * v.x()};
  }
};

SegmentFrameAxes AxesOf(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return {from, d.norm() > 1e-9 ? Eigen::Vector2d(d / d.norm()) : Eigen::Vector2d(1, 0)};
}

// A node where every scan said NONE is no node to the robot: a start there is a start inside the
// edge it leaves (the truth keeps that node as α_0), a passed one joins its two segments (d_n of
// the second's objects shifted by the first's length, ignoring the turn), and at the last one the
// robot is still inside its edge.
void MergeUndetectedNodes(ObservedSequence& out) {
  core::LocalizeRequest& r = out.request;
  if (r.first_node_detected && r.first_junction == core::JunctionType::kNone) r.first_node_detected = false;
  std::vector<core::ObservedStep> steps;
  for (size_t k = 0; k < r.steps.size(); ++k) {
    core::ObservedStep step = std::move(r.steps[k]);
    if (!steps.empty() && steps.back().junction == core::JunctionType::kNone) {
      core::ObservedStep& joined = steps.back();
      for (core::ObservedObject o : step.objects) {
        o.d_n_m += joined.travelled_m;
        joined.objects.push_back(o);
      }
      joined.travelled_m += step.travelled_m;
      joined.junction = step.junction;
      joined.turn_rad = step.turn_rad;
      ++out.diagnostics.nodes_passed_undetected;
      continue;
    }
    steps.push_back(std::move(step));
  }
  r.steps = std::move(steps);
}

}  // namespace

Status SequenceObservationOptions::Validate() const {
  if (!(object_miss_probability >= 0.0 && object_miss_probability <= 1.0)) {
    return InvalidArgument("object_miss_probability must be in [0, 1]");
  }
  if (!(false_positive_rate >= 0.0)) return InvalidArgument("false_positive_rate must be >= 0");
  if (!(spurious_d_e_m > 0.0)) return InvalidArgument("spurious_d_e_m must be > 0");
  if (!(node_scan_window_m >= 0.0)) return InvalidArgument("node_scan_window_m must be >= 0");
  return Status::Ok();
}

Result<ObservedSequence> ObserveWalk(const CorridorWalk& walk, const TrueCorridorGraph& graph,
                                     const SequenceSensors& sensors, const SequenceObservationOptions& options,
                                     sim::Rng& rng) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (sensors.world == nullptr || sensors.objects == nullptr || sensors.classifier == nullptr || !sensors.place_objects) {
    return InvalidArgument("the sequence's sensors need a world, its objects, a classifier and an object estimator");
  }
  if (walk.poses.empty() || walk.segments() == 0) return InvalidArgument("the walk drives nothing");
  const sim::World& world = *sensors.world;
  const sim::SimulationOptions& sim_options = sensors.simulation;
  sim::Rng slam_rng = rng.Fork(1), scan_rng = rng.Fork(2), detect_rng = rng.Fork(3), report_rng = rng.Fork(4);

  // SLAM poses along the walk (drift starts at zero: the robot's drift since its last correction).
  sim::PoseErrorModel pose_error(sim_options.slam, slam_rng);
  std::vector<Eigen::Vector2d> estimated(walk.poses.size());
  std::vector<double> estimated_yaw(walk.poses.size());
  for (size_t i = 0; i < walk.poses.size(); ++i) {
    const WalkPose& p = walk.poses[i];
    const double driven = i == 0 ? 0.0 : (p.position - walk.poses[i - 1].position).norm();
    const core::Pose e = pose_error.Estimate(core::Pose::Planar(p.position.x(), p.position.y(), p.yaw), driven);
    estimated[i] = e.translation.head<2>();
    estimated_yaw[i] = e.yaw();
  }

  ObservedSequence out;
  out.walk = walk;
  SequenceDiagnostics& diag = out.diagnostics;
  const sim::LaserScanner laser(world.grid, sim_options.scans);
  // The node's type: the vote of the non-NONE answers of the scans taken near it.
  // `facing_back`: the scans face against the travel (see ObserveWalk on the start node).
  auto node_type = [&](size_t node, size_t first_pose, size_t last_pose, bool facing_back = false) {
    std::array<int, 5> votes{};
    for (size_t i = first_pose; i <= last_pose && i < walk.poses.size(); ++i) {
      const WalkPose& p = walk.poses[i];
      if ((p.position - graph.nodes[node].position).norm() > options.node_scan_window_m) continue;
      sim::LaserReadings readings = laser.Scan(p.position, facing_back ? p.yaw + std::numbers::pi : p.yaw, scan_rng);
      core::Scan scan;
      scan.pose = core::Pose::Planar(estimated[i].x(), estimated[i].y(), estimated_yaw[i]);
      scan.angle_min_rad = static_cast<float>(sim_options.scans.angle_min_deg * std::numbers::pi / 180.0);
      scan.angle_increment_rad = static_cast<float>(sim_options.scans.angle_increment_deg * std::numbers::pi / 180.0);
      scan.range_max_m = static_cast<float>(sim_options.scans.range_max_m);
      scan.ranges_m = std::move(readings.ranges_m);
      scan.qualities = std::move(readings.qualities);
      auto type = sensors.classifier->Classify(scan);
      if (type.ok() && *type != core::JunctionType::kNone) ++votes[static_cast<size_t>(*type)];
    }
    const auto best = std::max_element(votes.begin() + 1, votes.end());
    const core::JunctionType type = options.true_node_types ? graph.nodes[node].type
                                    : *best == 0            ? core::JunctionType::kNone
                                                            : static_cast<core::JunctionType>(best - votes.begin());
    ++diag.nodes;
    diag.nodes_untyped += type == core::JunctionType::kNone ? 1 : 0;
    diag.nodes_mistyped += type != graph.nodes[node].type ? 1 : 0;
    return type;
  };
  const size_t window_poses = static_cast<size_t>(std::ceil(options.node_scan_window_m / walk.spacing_m)) + 1;
  auto clamp_before = [](size_t i, size_t n) { return i >= n ? i - n : 0; };

  out.request.first_node_detected = !walk.starts_inside;
  if (!walk.starts_inside) out.request.first_junction = node_type(walk.nodes[0], 0, window_poses, true);

  const sim::ObjectDetector detector(world.grid, *sensors.objects, sim_options.detections);
  std::vector<uint16_t> classes;
  for (const sim::PlacedObject& o : *sensors.objects) classes.push_back(o.class_id);
  const size_t last_segment = walk.segments() - 1;
  for (size_t s = 0; s < walk.segments(); ++s) {
    const size_t begin = s == 0 ? 0 : walk.node_poses[s - 1];
    const size_t end = walk.node_poses[s];
    const size_t node = walk.nodes[s + 1];
    core::ObservedStep step;
    const size_t next_end = s < last_segment ? walk.node_poses[s + 1] : end;
    // Scans while arriving: past the node the robot faces a new corridor and sees the junction side-on.
    step.junction = node_type(node, clamp_before(end, window_poses), end);

    double travelled = 0, true_length = 0;
    for (size_t i = begin + 1; i <= end; ++i) {
      travelled += (estimated[i] - estimated[i - 1]).norm();
      true_length += (walk.poses[i].position - walk.poses[i - 1].position).norm();
    }
    step.travelled_m = static_cast<float>(travelled);
    diag.length_errors_m.push_back(std::abs(travelled - true_length));

    if (s < last_segment) {
      // As the localizer reads a map's turns: between the straight lines joining the segment's
      // ends (SLAM positions), not the corridor's local heading, which bends along real edges.
      auto turn_of = [&](auto&& at) {
        return Wrap(Heading(at(end), at(next_end)) - Heading(at(begin), at(end)));
      };
      const double turn = turn_of([&](size_t i) { return estimated[i]; });
      const double true_turn = turn_of([&](size_t i) { return walk.poses[i].position; });
      step.turn_rad = static_cast<float>(turn);
      diag.turn_errors_rad.push_back(std::abs(Wrap(turn - true_turn)));
    }

    std::vector<SegmentFrame> frames;
    for (size_t i = begin; i <= end; ++i) {
      sim::DetectorOutput seen = detector.Detect(walk.poses[i].position, walk.poses[i].yaw, detect_rng);
      frames.push_back({estimated[i], estimated_yaw[i], std::move(seen.detections), std::move(seen.object_ids)});
    }
    const SegmentFrameAxes axes = AxesOf(estimated[begin], estimated[end]);
    const SegmentFrameAxes true_axes = AxesOf(walk.poses[begin].position, walk.poses[end].position);
    for (const PlacedSighting& o : sensors.place_objects(frames)) {
      ++diag.objects_placed;
      if (report_rng.Bernoulli(options.false_positive_rate) && !classes.empty()) {
        core::ObservedObject spurious;
        spurious.class_id = classes[static_cast<size_t>(report_rng.UniformInt(0, static_cast<int64_t>(classes.size()) - 1))];
        spurious.d_n_m = static_cast<float>(report_rng.Uniform(0.0, std::max(travelled, 0.1)));
        spurious.d_e_m = static_cast<float>(report_rng.Uniform(-options.spurious_d_e_m, options.spurious_d_e_m));
        step.objects.push_back(spurious);
        ++diag.objects_spurious;
      }
      if (report_rng.Bernoulli(options.object_miss_probability)) continue;
      const auto [d_n, d_e] = axes.Place(o.position);
      step.objects.push_back({o.class_id, static_cast<float>(d_e), static_cast<float>(d_n), 0});
      ++diag.objects_reported;
      if (o.true_object_id != 0 && o.true_object_id <= sensors.objects->size()) {
        const double true_d_n = true_axes.Place((*sensors.objects)[o.true_object_id - 1].position).first;
        diag.d_n_errors_m.push_back(std::abs(d_n - true_d_n));
      }
    }
    // In the order met along the segment, as a robot lists them.
    std::sort(step.objects.begin(), step.objects.end(),
              [](const core::ObservedObject& a, const core::ObservedObject& b) { return a.d_n_m < b.d_n_m; });
    out.request.steps.push_back(std::move(step));
  }
  MergeUndetectedNodes(out);
  return out;
}

}  // namespace placegraph::eval
