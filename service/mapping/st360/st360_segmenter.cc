#include "service/mapping/st360/st360_segmenter.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <set>

#include "service/mapping/st360/change_probability.h"
#include "service/mapping/st360/covisibility.h"

namespace placegraph::mapping::st360 {
namespace {

constexpr size_t kMaxEarlyDetectionsPerRobot = 8;

}  // namespace

St360Segmenter::St360Segmenter(const St360Options& options)
    : options_(options),
      calibration_(options.calibration),
      index_(options.place_match),
      local_(options.local_consistency),
      merger_(options.global_merge, options.change, options.place_match.search_radius_m, calibration_),
      matcher_(options.place_match, store_, index_, graph_,
               [this](uint32_t current, uint32_t reference) { return Change(current, reference).p_change; }),
      closures_(
          options.loop_closure, store_, graph_,
          [this](uint32_t current, uint32_t reference) { return Change(current, reference).p_change; },
          [this](uint64_t a, uint64_t b) { return Separated(a, b); }) {
  assert(options.Validate().ok());
}

St360Segmenter::RobotState& St360Segmenter::Robot(const std::string& robot_id) {
  const uint32_t robot = store_.RobotIndex(robot_id);
  while (robots_.size() <= robot) robots_.emplace_back(options_.scene_reference, options_.doorway);
  return robots_[robot];
}

std::vector<core::PlaceChange> St360Segmenter::AddKeyframe(const core::Keyframe& keyframe) {
  call_first_seq_ = static_cast<uint32_t>(store_.size());
  RobotState& robot = Robot(keyframe.robot_id);
  if (robot.newest && keyframe.keyframe_id <= store_[*robot.newest].keyframe_id) return {};
  const uint32_t robot_index = *store_.FindRobot(keyframe.robot_id);
  const uint32_t seq = store_.Add(robot_index, keyframe);
  robot.newest = seq;
  for (auto it = robot.early.begin(); it != robot.early.end(); ++it) {
    if (it->keyframe_id != keyframe.keyframe_id) continue;
    store_[seq].objects = ClassCounts::FromDetections(it->detections, options_.change.min_confidence);
    store_[seq].objects_known = true;
    robot.early.erase(it);
    break;
  }
  robot.pending.push_back(seq);
  Drain(robot_index, /*flush=*/false);
  RetryLoopClosures();
  return log_.Take();
}

std::vector<core::PlaceChange> St360Segmenter::AddDetections(const core::DetectionSet& detections) {
  call_first_seq_ = static_cast<uint32_t>(store_.size());
  RobotState& robot = Robot(detections.robot_id);
  const uint32_t robot_index = *store_.FindRobot(detections.robot_id);
  const std::optional<uint32_t> seq = store_.Find(robot_index, detections.keyframe_id);
  if (!seq) {
    if (!robot.newest || detections.keyframe_id > store_[*robot.newest].keyframe_id) {
      if (robot.early.size() == kMaxEarlyDetectionsPerRobot) robot.early.erase(robot.early.begin());
      robot.early.push_back(detections);
    }
    return {};
  }
  KeyframeRecord& record = store_[*seq];
  if (record.objects_known) return {};
  record.objects = ClassCounts::FromDetections(detections.detections, options_.change.min_confidence);
  record.objects_known = true;
  if (record.decided && record.place != 0) {
    const uint64_t place = graph_.Live(record.place);
    graph_.AddObjects(place, record.objects, log_);
    merger_.MarkChanged(place);
  }
  Drain(robot_index, /*flush=*/false);
  RetryLoopClosures();
  return log_.Take();
}

std::vector<core::PlaceChange> St360Segmenter::AddLoopClosure(const core::LoopClosure& loop_closure) {
  call_first_seq_ = static_cast<uint32_t>(store_.size());
  const std::optional<uint32_t> current = store_.Find({loop_closure.robot_id, loop_closure.keyframe_id});
  const std::optional<uint32_t> matched = store_.Find({loop_closure.matched_robot_id, loop_closure.matched_keyframe_id});
  if (!current || !matched || *current == *matched) return {};
  closures_.Offer(*current, *matched, [this](uint64_t source, uint64_t target) { MergePlaces(source, target); });
  return log_.Take();
}

std::vector<core::PlaceChange> St360Segmenter::AddScan(const core::Scan& scan) {
  if (!options_.doorway.enabled || scan.keyframe_id == 0) return {};
  RobotState& robot = Robot(scan.robot_id);
  // Only a scan whose keyframe may still start a judged step is worth keeping.
  if (robot.last_decided && scan.keyframe_id < store_[*robot.last_decided].keyframe_id) return {};
  robot.passage.KeepScan(scan.keyframe_id, ToScanPoints(scan));
  return {};
}

std::vector<core::PlaceChange> St360Segmenter::Flush() {
  call_first_seq_ = static_cast<uint32_t>(store_.size());
  for (uint32_t robot = 0; robot < robots_.size(); ++robot) Drain(robot, /*flush=*/true);
  RetryLoopClosures();
  closures_.Clear();  // every keyframe is decided now: the rest can never apply
  if (options_.global_merge.enabled) RunGlobalMerge();
  return log_.Take();
}

std::optional<uint64_t> St360Segmenter::PlaceOf(const core::KeyframeRef& keyframe) const {
  const std::optional<uint32_t> seq = store_.Find(keyframe);
  if (!seq || store_[*seq].place == 0) return std::nullopt;
  return graph_.Live(store_[*seq].place);
}

void St360Segmenter::Drain(uint32_t robot_index, bool flush) {
  RobotState& robot = robots_[robot_index];
  const size_t wait = static_cast<size_t>(options_.change.max_detection_wait_keyframes);
  while (!robot.pending.empty()) {
    const uint32_t seq = robot.pending.front();
    const bool ready =
        flush || !options_.change.use_objects || store_[seq].objects_known || robot.pending.size() > wait;
    if (!ready) break;
    robot.pending.pop_front();
    Decide(seq);
  }
}

void St360Segmenter::Decide(uint32_t seq) {
  KeyframeRecord& record = store_[seq];
  RobotState& robot = robots_[record.robot];
  record.decided = true;
  if (record.tracking == core::TrackingState::kLost) {
    robot.lost = true;
    return;
  }
  const uint64_t current = graph_.Live(robot.place);
  const bool resumed = current != 0 && (robot.lost || record.tracking == core::TrackingState::kRelocalized);
  robot.lost = false;
  const bool match = options_.place_match.enabled;

  if (current == 0) {  // the robot's first placed keyframe: another robot may have mapped here
    const std::optional<uint64_t> known = match ? matcher_.Match(seq, std::nullopt) : std::nullopt;
    PlaceKeyframe(seq, known ? *known : graph_.CreatePlace(log_), 0, /*leads=*/true);
    return;
  }
  if (resumed) {
    // §III-E: far from where it was lost, the robot is elsewhere, and how it got there is unknown
    // (no edge).
    const std::optional<uint32_t> anchor = robot.last_reference ? robot.last_reference : robot.selector.last_leader();
    if (anchor && (store_[*anchor].position - record.position).norm() > options_.tracking_lost.new_place_distance_m) {
      const std::optional<uint64_t> known =
          match && options_.tracking_lost.join_known_place ? matcher_.Match(seq, std::nullopt) : std::nullopt;
      PlaceKeyframe(seq, known ? *known : graph_.CreatePlace(log_), 0, /*leads=*/true);
      return;
    }
  }
  // Turning on the spot changes no place: the landmark camera sees all round, so a change here
  // is only the tracker's noise (it still teaches the calibration).
  const bool on_the_spot =
      robot.last_decided &&
      (store_[*robot.last_decided].position - record.position).norm() <= options_.calibration.same_spot_m;
  const bool through_doorway = StepThroughDoorway(robot, seq);
  if (through_doorway) {
    const Eigen::Vector2d door = 0.5 * (store_[*robot.last_decided].position + record.position);
    if (const auto ended = robot.passage.OnDoorwayStep(door, seq, current)) EndPassage(record.robot, *ended, current);
  }
  const std::optional<uint32_t> reference = robot.selector.Select(record.position);
  if (!reference || (on_the_spot && options_.calibration.enabled)) {
    PlaceKeyframe(seq, current, 0, /*leads=*/false);
    return;
  }
  robot.last_reference = reference;
  const ChangeEvidence evidence = Change(seq, *reference);
  // Through a doorway the robot has left its place: the place beyond is another one, known or new.
  const bool left_through_doorway =
      through_doorway && evidence.p_change > options_.doorway.change_threshold;
  if (!evidence.changed && !left_through_doorway) {
    const std::optional<uint64_t> better =
        match ? matcher_.Better(seq, *reference, current, evidence.p_change) : std::nullopt;
    if (better) {
      PlaceKeyframe(seq, *better, current, /*leads=*/true);
    } else {
      PlaceKeyframe(seq, current, 0, /*leads=*/false);
    }
    return;
  }
  const std::optional<uint64_t> known =
      match ? matcher_.Match(seq, reference, left_through_doorway ? current : 0) : std::nullopt;
  if (known && *known == current) {
    PlaceKeyframe(seq, current, 0, /*leads=*/false);
    return;
  }
  PlaceKeyframe(seq, known ? *known : graph_.CreatePlace(log_), current, /*leads=*/true);
}

void St360Segmenter::PlaceKeyframe(uint32_t seq, uint64_t place, uint64_t from, bool leads) {
  KeyframeRecord& record = store_[seq];
  RobotState& robot = robots_[record.robot];
  if (const auto ended = robot.passage.OnPlaced(place, [this](uint64_t p) { return graph_.Live(p); })) {
    EndPassage(record.robot, *ended, place);
  }
  record.place = place;
  record.leads_place = leads;
  const core::KeyframeRef ref = store_.Ref(seq);
  graph_.AddKeyframe(place, ref, seq, record.position, record.objects, log_);
  if (from != 0 && from != place) graph_.Traverse(from, place, log_);
  if (seq < call_first_seq_) log_.KeyframeAssigned(place, ref);
  if (robot.last_decided && !store_[*robot.last_decided].landmarks_released) {
    const KeyframeRecord& previous = store_[*robot.last_decided];
    calibration_.Observe(CovisibilityRatio(record.landmarks, previous.landmarks),
                         (record.position - previous.position).norm());
  }
  robot.last_decided = seq;
  robot.place = place;
  record.holders = 2 + (index_.Offer(place, seq, record.position) ? 1 : 0);
  if (const std::optional<uint32_t> gone = robot.selector.Add(seq, record.position, leads)) LetGo(*gone);
  if (const std::optional<uint32_t> gone = local_.Add(seq, record.position)) LetGo(*gone);
  merger_.MarkChanged(place);
  if (options_.global_merge.enabled && options_.global_merge.affinity_threshold > 0.0) RecordAffinity(seq);
  if (options_.local_consistency.enabled) CheckLocalConsistency(seq);
  if (merger_.CountKeyframe() && options_.global_merge.enabled) RunGlobalMerge();
}

ChangeEvidence St360Segmenter::Change(uint32_t current, uint32_t reference) const {
  return ChangeProbability(options_.change, store_[current].view(), store_[reference].view(),
                           calibration_.same_spot_ratio());
}

bool St360Segmenter::StepThroughDoorway(const RobotState& robot, uint32_t seq) const {
  if (!options_.doorway.enabled || !robot.last_decided) return false;
  return robot.passage.StepCrosses(store_[*robot.last_decided].keyframe_id, store_[seq].position);
}

void St360Segmenter::LetGo(uint32_t seq) {
  KeyframeRecord& record = store_[seq];
  assert(record.holders > 0);
  if (--record.holders > 0 || !options_.release_landmarks) return;
  record.landmarks.Release();
  record.landmarks_released = true;
  ++landmarks_released_;
}

void St360Segmenter::EndPassage(uint32_t robot_index, const DoorwayPassage::Ended& ended, uint64_t place) {
  DoorwayPassage& passage = robots_[robot_index].passage;
  // A doorway lies between where the passage began and where the robot is now.
  const uint64_t before = graph_.Live(ended.from);
  if (before != 0 && before != place) {
    doorways_.Observe(before, place, 1.0);
    passage.ForgetExcursion();
  } else if (before == place) {
    if (const auto excursion = passage.ChangedNoPlace(place, ended)) {
      SplitExcursion(robot_index, place, *excursion, ended.first);
    }
  }
}

void St360Segmenter::SplitExcursion(uint32_t robot_index, uint64_t place, const DoorwayPassage::Excursion& excursion,
                                    uint32_t end) {
  const DoorwayOptions& o = options_.doorway;
  const uint32_t first = excursion.first;
  std::set<uint32_t> inside;
  for (uint32_t seq = first; seq < end; ++seq) {
    const KeyframeRecord& k = store_[seq];
    if (k.robot != robot_index || !k.decided || k.place == 0) continue;
    if (graph_.Live(k.place) != place) return;  // not one stay after all
    inside.insert(seq);
    if (inside.size() > static_cast<size_t>(o.excursion_max_keyframes)) return;  // a stay, not a look in
  }
  // The last keyframe before the step back out is inside too; the place keeps what lies outside.
  if (inside.size() < static_cast<size_t>(o.excursion_min_keyframes) || inside.size() >= graph_.keyframe_count(place)) {
    return;
  }
  // The place may be the room itself, joined a step before its door on a revisit: then most of
  // its references around the door lie beyond it, and the keyframes already are where they belong.
  double reach = 0.0;
  for (uint32_t seq : inside) reach = std::max(reach, (store_[seq].position - excursion.door).norm());
  // The step to `first` went in, from `door`, its midpoint.
  const Eigen::Vector2d inward = store_[first].position - excursion.door;
  size_t beyond = 0;
  const auto references = index_.ReferencesOf(place, excursion.door, reach,
                                              [&](uint32_t seq) { return inside.count(seq) > 0; });
  for (const Eigen::Vector2d& p : references) {
    if ((p - excursion.door).dot(inward) > 0.0) ++beyond;
  }
  if (2 * beyond > references.size()) return;
  const uint64_t room = graph_.Split(
      place, inside, [this](uint32_t seq) { return store_[seq].position; },
      [this](uint32_t seq) -> const ClassCounts& { return store_[seq].objects; }, log_);
  for (uint32_t seq : inside) {
    store_[seq].place = room;
    log_.KeyframeAssigned(room, store_.Ref(seq));
  }
  std::vector<std::pair<uint32_t, Eigen::Vector2d>> moved;
  for (uint32_t seq : inside) moved.emplace_back(seq, store_[seq].position);
  index_.Reassign(place, moved, room);
  graph_.Traverse(place, room, log_);
  graph_.Traverse(room, place, log_);
  doorways_.Observe(place, room, 1.0);  // in and out
  doorways_.Observe(place, room, 1.0);
  merger_.MarkChanged(place);
  merger_.MarkChanged(room);
}

bool St360Segmenter::Separated(uint64_t a, uint64_t b) const {
  const int needed = options_.doorway.separating_crossings;
  return options_.doorway.enabled && needed > 0 && doorways_.Between(a, b).pairs >= static_cast<uint32_t>(needed);
}

void St360Segmenter::MergePlaces(uint64_t source, uint64_t target) {
  graph_.Merge(source, target, log_);
  index_.Relabel(source, target);
  affinity_.Merge(source, target);
  doorways_.Merge(source, target);
  merger_.MarkChanged(target);
}

void St360Segmenter::CheckLocalConsistency(uint32_t seq) {
  const KeyframeRecord& record = store_[seq];
  const std::optional<uint32_t> reference = robots_[record.robot].last_reference;
  const auto skip = [&](uint32_t other) {
    return options_.local_consistency.skip_own_recent && store_[other].robot == record.robot &&
           (!reference || other > *reference);
  };
  const auto separated = [this](uint64_t a, uint64_t b) { return Separated(a, b); };
  if (const auto target = local_.Correction(seq, store_, graph_, skip, separated, calibration_.same_spot_ratio())) {
    MergePlaces(graph_.Live(record.place), *target);
  }
}

void St360Segmenter::RecordAffinity(uint32_t seq) {
  const KeyframeRecord& record = store_[seq];
  const uint64_t place = graph_.Live(record.place);
  for (uint32_t other : local_.Surrounding(seq, store_, options_.global_merge.affinity_radius_m, nullptr)) {
    const KeyframeRecord& r = store_[other];
    const uint64_t other_place = graph_.Live(r.place);
    if (!r.valid()) continue;
    affinity_.Observe(place, other_place, calibration_.Normalize(CovisibilityRatio(record.landmarks, r.landmarks)));
    if (other_place != place) merger_.MarkChanged(other_place);
  }
}

void St360Segmenter::RunGlobalMerge() {
  merger_.Run(
      graph_, index_, store_, affinity_, [this](uint64_t place) { return Occupied(place); },
      [this](const GlobalMerger::Merge& m) { MergePlaces(m.source, m.target); },
      [this](uint64_t a, uint64_t b) { return Separated(a, b); });
}

bool St360Segmenter::Occupied(uint64_t place) const {
  const auto parked = [this](const RobotState& robot) {
    const int after = options_.global_merge.parked_after_keyframes;
    return after > 0 && robot.newest && store_.size() - *robot.newest > static_cast<size_t>(after);
  };
  for (const RobotState& robot : robots_) {
    if (graph_.Live(robot.place) == place && !parked(robot)) return true;
  }
  return false;
}

void St360Segmenter::RetryLoopClosures() {
  closures_.Retry([this](uint64_t source, uint64_t target) { MergePlaces(source, target); });
}

}  // namespace placegraph::mapping::st360
