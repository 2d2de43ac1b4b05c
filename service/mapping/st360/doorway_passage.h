// One robot's passages through doorways (departure §11): the scans its next steps are judged
// with, and which doorway steps make one passage, from which place to which. The segmenter feeds
// it every decided keyframe and acts on the passages it reports ended.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_DOORWAY_PASSAGE_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_DOORWAY_PASSAGE_H_

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <utility>

#include <Eigen/Core>

#include "service/mapping/st360/doorway_detector.h"

namespace placegraph::mapping::st360 {

class DoorwayPassage {
 public:
  explicit DoorwayPassage(const DoorwayOptions& options) : options_(options) {}

  // Keeps the scan taken at keyframe `keyframe_id` (the newest kMaxScans): a decision waits at
  // most max_detection_wait_keyframes keyframes, so a step's first keyframe is among them.
  void KeepScan(uint64_t keyframe_id, ScanPoints points);
  // Whether the step from keyframe `from_keyframe_id` to `to` crosses a doorway its scan saw.
  bool StepCrosses(uint64_t from_keyframe_id, const Eigen::Vector2d& to) const;

  struct Ended {
    uint64_t from = 0;   // the place the robot was in lookback_keyframes before the first doorway step
    uint32_t first = 0;  // the keyframe that first step reached
    Eigen::Vector2d door = Eigen::Vector2d::Zero();  // that step's midpoint
  };
  // A doorway step with midpoint `door` reaches keyframe `seq`, the robot being in `current`: it
  // belongs to the open passage when within settle_keyframes of its last step and same_doorway_m
  // of its door; else a passage begins, and the open one, if any, ends (returned).
  std::optional<Ended> OnDoorwayStep(const Eigen::Vector2d& door, uint32_t seq, uint64_t current);
  // The robot's next keyframe was placed in live `place`; `live` maps a stored place to its live
  // one. The passage ends (returned) settle_keyframes keyframes after its last doorway step.
  std::optional<Ended> OnPlaced(uint64_t place, const std::function<uint64_t(uint64_t)>& live);

  struct Excursion {
    uint64_t place = 0;  // the place a passage led into without changing it
    uint32_t first = 0;  // the keyframe past its doorway
    Eigen::Vector2d door = Eigen::Vector2d::Zero();  // the midpoint of the step to `first`
  };
  // A passage ended in the place it began in (`place`): the way in to a room the change test
  // missed (remembered), or, through the same doorway, the way back out of it (returned: its
  // keyframes from `first` to the ended passage's `first` were beyond the door).
  std::optional<Excursion> ChangedNoPlace(uint64_t place, const Ended& ended);
  // A passage changed place: no excursion is open.
  void ForgetExcursion() { excursion_.reset(); }

  static constexpr size_t kMaxScans = 8;

 private:
  DoorwayOptions options_;
  std::deque<std::pair<uint64_t, ScanPoints>> scans_;  // newest few, by keyframe id
  std::deque<uint64_t> recent_places_;  // of the robot's newest lookback_keyframes placed keyframes
  std::optional<Ended> open_;           // the passage whose far side is not read yet
  Eigen::Vector2d passage_door_ = Eigen::Vector2d::Zero();  // the door of the newest passage, ended or not
  int steps_since_doorway_ = std::numeric_limits<int>::max() / 2;  // placed keyframes since the last doorway step
  std::optional<Excursion> excursion_;  // while the robot stays in that place
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_DOORWAY_PASSAGE_H_
