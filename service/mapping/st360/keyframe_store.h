// Every keyframe the segmenter has seen, numbered in arrival order (its "seq"), with what the
// change test needs of it and the place it was given. The segmenter and its culling steps read it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_STORE_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_STORE_H_

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"
#include "service/mapping/st360/change_probability.h"
#include "service/mapping/st360/class_counts.h"
#include "service/mapping/st360/landmark_set.h"

namespace placegraph::mapping::st360 {

// Members ordered largest first: a map keeps one per keyframe, so padding counts.
struct KeyframeRecord {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  uint64_t keyframe_id = 0;
  uint64_t place = 0;    // the place it was put in (follow merged_into); 0: none
  LandmarkSet landmarks;  // ascending, duplicate-free
  ClassCounts objects;
  uint32_t robot = 0;  // index into KeyframeStore::robot_names()
  core::TrackingState tracking = core::TrackingState::kOk;
  bool objects_known = false;  // its DetectionSet has arrived (possibly empty)
  bool decided = false;        // its place decision has been taken
  bool leads_place = false;    // it started its robot's stay in a place (Algorithm 1, line 9)
  // The grids and the index that still hold it (scene reference, local consistency, place
  // references); when none does, its landmark ids are released (St360Options::release_landmarks).
  uint8_t holders = 0;
  bool landmarks_released = false;

  // Valid for Algorithm 1 (line 3): decided, tracked and in a place.
  bool valid() const { return decided && place != 0 && tracking != core::TrackingState::kLost; }
  SceneView view() const { return {landmarks, objects}; }
};

class KeyframeStore {
 public:
  // The robot's index, registering a new robot.
  uint32_t RobotIndex(const std::string& robot_id);
  // nullopt for a robot never seen.
  std::optional<uint32_t> FindRobot(const std::string& robot_id) const;
  const std::string& robot_name(uint32_t robot) const { return robot_names_[robot]; }
  size_t robot_count() const { return robot_names_.size(); }

  // Stores a keyframe (landmark ids normalised) and returns its seq.
  uint32_t Add(uint32_t robot, const core::Keyframe& keyframe);
  std::optional<uint32_t> Find(uint32_t robot, uint64_t keyframe_id) const;
  std::optional<uint32_t> Find(const core::KeyframeRef& ref) const;

  KeyframeRecord& operator[](uint32_t seq) { return records_[seq]; }
  const KeyframeRecord& operator[](uint32_t seq) const { return records_[seq]; }
  size_t size() const { return records_.size(); }
  core::KeyframeRef Ref(uint32_t seq) const { return {robot_names_[records_[seq].robot], records_[seq].keyframe_id}; }

 private:
  // The position in `seqs` (a robot's) of the first keyframe whose id is not below `keyframe_id`.
  size_t LowerBound(const std::vector<uint32_t>& seqs, uint64_t keyframe_id) const;

  // A deque: a growing map never holds the old and the new array at once, as a vector's growth would.
  std::deque<KeyframeRecord> records_;
  std::vector<std::string> robot_names_;
  std::unordered_map<std::string, uint32_t> robot_index_;
  // Per robot, its seqs by ascending keyframe id (4 bytes a keyframe; found by binary search).
  std::vector<std::vector<uint32_t>> seqs_of_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_STORE_H_
