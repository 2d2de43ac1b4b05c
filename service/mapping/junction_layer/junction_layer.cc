#include "service/mapping/junction_layer/junction_layer.h"

#include <cassert>
#include <utility>

#include "service/mapping/junction_layer/heading.h"

namespace placegraph::mapping::junction_layer {
namespace {

using Kind = core::JunctionChange::Kind;

}  // namespace

JunctionLayer::JunctionLayer(const JunctionLayerOptions& options,
                             const junctions::JunctionClassifierInterface* classifier)
    : options_(options),
      classifier_(classifier),
      clusters_(options.clustering),
      passes_(options.patrol) {
  assert(options_.Validate().ok());
}

std::vector<core::JunctionChange> JunctionLayer::AddScan(const core::Scan& scan) {
  ScanPose pose{scan.robot_id, scan.scan_id, scan.stamp_ns,
                      Eigen::Vector2d(scan.pose.translation.x(), scan.pose.translation.y()), scan.pose.yaw(),
                      {scan.robot_id, scan.keyframe_id},
                      std::nullopt};
  pose.observed_at = PlaceObservation(scan, pose.position, pose.yaw, options_.placement);
  return Step(pose, [&]() -> std::optional<core::JunctionType> {
    if (classifier_ == nullptr) return std::nullopt;
    Result<core::JunctionType> type = classifier_->Classify(scan);
    if (!type.ok()) return std::nullopt;  // too few usable beams: no observation
    return *type;
  });
}

std::vector<core::JunctionChange> JunctionLayer::Step(
    const ScanPose& pose, const std::function<std::optional<core::JunctionType>()>& classify) {
  RobotState& robot = robots_.try_emplace(pose.robot_id, options_.gate).first->second;
  if (robot.has_scan && pose.scan_id <= robot.last_scan_id) return {};  // a repeat, or out of order
  if (robot.has_scan) robot.odometer_m += (pose.position - robot.last_position).norm();
  robot.has_scan = true;
  robot.last_scan_id = pose.scan_id;
  robot.last_position = pose.position;

  std::vector<core::JunctionChange> changes;
  const bool straight = robot.gate.Add(pose.position, pose.yaw);
  std::optional<uint64_t> observed;
  if (straight) {
    if (std::optional<core::JunctionType> type = classify()) {
      ++classified_;
      const Eigen::Vector2d at = pose.observed_at.value_or(pose.position);
      clusters_.Expose(at);
      if (*type != core::JunctionType::kNone) {
        observed = clusters_.Add({at, *type, pose.keyframe}, changes);
        Follow(changes);
      }
    }
  }
  if (!observed) clusters_.Reconsider(changes);  // an observation settled its own cluster already
  std::map<uint64_t, double> distances;
  for (uint64_t id : clusters_.Near(pose.position, options_.patrol.pass_radius_m)) {
    const Cluster& c = *clusters_.Find(id);
    distances[id] = ((c.junction_id ? c.position() : c.centroid()) - pose.position).norm();
  }
  for (const EndedPass& ended : passes_.Step(pose.robot_id, robot.odometer_m, pose.stamp_ns, pose.yaw, distances, straight, observed)) {
    EndPass(pose.robot_id, robot, ended, changes);
  }
  return changes;
}

void JunctionLayer::Follow(std::vector<core::JunctionChange>& changes) {
  for (const auto& [from, into] : clusters_.TakeMerges()) {
    passes_.Merge(from, into);
    auto missed = misses_.find(from);
    if (missed != misses_.end()) {
      misses_.erase(missed);  // the survivor's record stands: it was just observed
    }
  }
  std::vector<std::pair<uint64_t, uint64_t>> merged;  // junction ids
  for (const core::JunctionChange& c : changes) {
    if (c.kind == Kind::kJunctionMerged) merged.emplace_back(c.id, c.merged_into);
  }
  for (const auto& [from, into] : merged) {
    edges_.MergeJunction(from, into, changes);
    for (auto& [id, robot] : robots_) {
      if (robot.last_junction == from) robot.last_junction = into;
    }
  }
}

void JunctionLayer::EndPass(const std::string& robot_id, RobotState& robot, const EndedPass& ended,
                            std::vector<core::JunctionChange>& changes) {
  const Cluster* cluster = clusters_.Find(ended.cluster);
  if (cluster == nullptr) return;
  const uint64_t junction = cluster->junction_id;
  if (ended.pass.observed) {
    misses_.erase(ended.cluster);
  } else if (ended.pass.straight && ++misses_[ended.cluster] >= options_.patrol.max_missed_passes) {
    // Passed again and again without being observed: gone (a door closed, a corridor blocked).
    clusters_.Remove(ended.cluster, changes);
    passes_.Forget(ended.cluster);
    misses_.erase(ended.cluster);
    if (junction != 0) {
      edges_.RemoveJunction(junction, changes);
      for (auto& [id, r] : robots_) {
        if (r.last_junction == junction) r.last_junction = 0;
      }
    }
    return;
  }
  if (junction == 0) return;  // a candidate is no node: no edge yet
  if (robot.last_junction != 0 && robot.last_junction != junction &&
      clusters_.FindJunction(robot.last_junction) != nullptr) {
    const double length = ended.pass.odometer_m - robot.last_odometer_m;
    if (length > 0 && length <= options_.edges.max_length_m) {
      // The corridor's own turn: arriving here against leaving there (a robot that turned round
      // at a dead end left it the way it came).
      std::optional<double> seconds;
      if (ended.pass.stamp_ns >= robot.last_stamp_ns) seconds = (ended.pass.stamp_ns - robot.last_stamp_ns) * 1e-9;
      const uint64_t edge = edges_.Traverse(robot.last_junction, junction, length,
                                            HeadingDifference(ended.pass.entry_yaw, robot.last_exit_yaw), seconds, changes);
      if (edge != 0) traversals_.push_back({robot_id, edge, robot.last_junction, seconds});
    }
  }
  robot.last_junction = junction;
  robot.last_odometer_m = ended.pass.odometer_m;
  robot.last_stamp_ns = ended.pass.stamp_ns;
  robot.last_exit_yaw = ended.pass.exit_yaw;
}

std::optional<Eigen::Vector2d> JunctionLayer::JunctionPosition(uint64_t id) const {
  const Cluster* cluster = clusters_.FindJunction(id);
  if (cluster == nullptr) return std::nullopt;
  return cluster->position();
}

std::map<uint64_t, core::Junction> JunctionLayer::junctions() const {
  std::map<uint64_t, core::Junction> live;
  for (const auto& [id, c] : clusters_.clusters()) {
    if (c.junction_id != 0) live.emplace(c.junction_id, c.AsJunction());
  }
  return live;
}

}  // namespace placegraph::mapping::junction_layer
