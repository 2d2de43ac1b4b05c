#include "service/mapping/st360/keyframe_store.h"

#include <cassert>

#include "service/mapping/st360/covisibility.h"

namespace placegraph::mapping::st360 {

uint32_t KeyframeStore::RobotIndex(const std::string& robot_id) {
  auto [it, inserted] = robot_index_.try_emplace(robot_id, static_cast<uint32_t>(robot_names_.size()));
  if (inserted) {
    robot_names_.push_back(robot_id);
    seq_of_.emplace_back();
  }
  return it->second;
}

std::optional<uint32_t> KeyframeStore::FindRobot(const std::string& robot_id) const {
  auto it = robot_index_.find(robot_id);
  if (it == robot_index_.end()) return std::nullopt;
  return it->second;
}

uint32_t KeyframeStore::Add(uint32_t robot, const core::Keyframe& keyframe) {
  assert(robot < robot_names_.size());
  const uint32_t seq = static_cast<uint32_t>(records_.size());
  KeyframeRecord& r = records_.emplace_back();
  r.robot = robot;
  r.keyframe_id = keyframe.keyframe_id;
  r.position = keyframe.pose.translation.head<2>();
  r.tracking = keyframe.tracking;
  r.landmarks = NormalizedLandmarkIds(keyframe.landmark_ids);
  seq_of_[robot][keyframe.keyframe_id] = seq;
  return seq;
}

std::optional<uint32_t> KeyframeStore::Find(uint32_t robot, uint64_t keyframe_id) const {
  if (robot >= seq_of_.size()) return std::nullopt;
  auto it = seq_of_[robot].find(keyframe_id);
  if (it == seq_of_[robot].end()) return std::nullopt;
  return it->second;
}

std::optional<uint32_t> KeyframeStore::Find(const core::KeyframeRef& ref) const {
  const std::optional<uint32_t> robot = FindRobot(ref.robot_id);
  if (!robot) return std::nullopt;
  return Find(*robot, ref.keyframe_id);
}

}  // namespace placegraph::mapping::st360
