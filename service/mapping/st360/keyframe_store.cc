#include "service/mapping/st360/keyframe_store.h"

#include <algorithm>
#include <cassert>

#include "service/mapping/st360/covisibility.h"

namespace placegraph::mapping::st360 {

uint32_t KeyframeStore::RobotIndex(const std::string& robot_id) {
  auto [it, inserted] = robot_index_.try_emplace(robot_id, static_cast<uint32_t>(robot_names_.size()));
  if (inserted) {
    robot_names_.push_back(robot_id);
    seqs_of_.emplace_back();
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
  r.landmarks = LandmarkSet(NormalizedLandmarkIds(keyframe.landmark_ids));
  std::vector<uint32_t>& seqs = seqs_of_[robot];
  // Robots send ids in order: appended. Another order goes to its place; a repeated id names the newest.
  if (seqs.empty() || records_[seqs.back()].keyframe_id < keyframe.keyframe_id) {
    seqs.push_back(seq);
  } else if (const size_t at = LowerBound(seqs, keyframe.keyframe_id); records_[seqs[at]].keyframe_id == keyframe.keyframe_id) {
    seqs[at] = seq;
  } else {
    seqs.insert(seqs.begin() + static_cast<std::ptrdiff_t>(at), seq);
  }
  return seq;
}

size_t KeyframeStore::LowerBound(const std::vector<uint32_t>& seqs, uint64_t keyframe_id) const {
  return static_cast<size_t>(std::lower_bound(seqs.begin(), seqs.end(), keyframe_id,
                                              [this](uint32_t seq, uint64_t id) { return records_[seq].keyframe_id < id; }) -
                             seqs.begin());
}

std::optional<uint32_t> KeyframeStore::Find(uint32_t robot, uint64_t keyframe_id) const {
  if (robot >= seqs_of_.size()) return std::nullopt;
  const std::vector<uint32_t>& seqs = seqs_of_[robot];
  // Most look-ups name the robot's newest keyframe (its detections, its scan).
  if (!seqs.empty() && records_[seqs.back()].keyframe_id == keyframe_id) return seqs.back();
  const size_t at = LowerBound(seqs, keyframe_id);
  if (at == seqs.size() || records_[seqs[at]].keyframe_id != keyframe_id) return std::nullopt;
  return seqs[at];
}

std::optional<uint32_t> KeyframeStore::Find(const core::KeyframeRef& ref) const {
  const std::optional<uint32_t> robot = FindRobot(ref.robot_id);
  if (!robot) return std::nullopt;
  return Find(*robot, ref.keyframe_id);
}

}  // namespace placegraph::mapping::st360
