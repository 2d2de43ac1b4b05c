#include "service/mapping/st360/doorway_passage.h"

namespace placegraph::mapping::st360 {

void DoorwayPassage::KeepScan(uint64_t keyframe_id, ScanPoints points) {
  if (scans_.size() == kMaxScans) scans_.pop_front();
  scans_.emplace_back(keyframe_id, std::move(points));
}

bool DoorwayPassage::StepCrosses(uint64_t from_keyframe_id, const Eigen::Vector2d& to) const {
  for (const auto& [keyframe_id, scan] : scans_) {
    if (keyframe_id == from_keyframe_id) return CrossesDoorway(scan, to, options_);
  }
  return false;
}

std::optional<DoorwayPassage::Ended> DoorwayPassage::OnDoorwayStep(const Eigen::Vector2d& door, uint32_t seq,
                                                                   uint64_t current) {
  // A doorway often shows in several steps in a row: steps close in time and place are one
  // passage. A new one starts where the robot was a few keyframes back, as the change test may
  // fire just before the door.
  // (A passage already ended goes on too, without opening again.)
  const bool same_doorway = steps_since_doorway_ <= options_.settle_keyframes &&
                            (door - passage_door_).norm() <= options_.same_doorway_m;
  std::optional<Ended> ended;
  if (!same_doorway) {
    ended = std::exchange(open_, std::nullopt);  // the next doorway came first
    open_ = Ended{recent_places_.empty() ? current : recent_places_.front(), seq, door};
    passage_door_ = door;
  }
  steps_since_doorway_ = -1;  // this keyframe is placed next: 0 steps since
  return ended;
}

std::optional<DoorwayPassage::Ended> DoorwayPassage::OnPlaced(uint64_t place,
                                                              const std::function<uint64_t(uint64_t)>& live) {
  ++steps_since_doorway_;
  if (excursion_ && live(excursion_->place) != place) excursion_.reset();
  std::optional<Ended> ended;
  // The far side is read settle_keyframes keyframes from the last doorway step, this one counted.
  if (open_ && steps_since_doorway_ == options_.settle_keyframes - 1) ended = std::exchange(open_, std::nullopt);
  recent_places_.push_back(place);
  if (recent_places_.size() > static_cast<size_t>(options_.lookback_keyframes)) recent_places_.pop_front();
  return ended;
}

std::optional<DoorwayPassage::Excursion> DoorwayPassage::ChangedNoPlace(uint64_t place, const Ended& ended) {
  if (!options_.excursions) return std::nullopt;
  if (!excursion_ || (excursion_->door - ended.door).norm() > options_.same_doorway_m) {
    excursion_ = Excursion{place, ended.first, ended.door};  // in, perhaps
    return std::nullopt;
  }
  return std::exchange(excursion_, std::nullopt);  // back out through the doorway it came in by
}

}  // namespace placegraph::mapping::st360
