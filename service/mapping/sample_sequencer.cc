#include "service/mapping/sample_sequencer.h"

#include <algorithm>
#include <cassert>
#include <iterator>
#include <tuple>

namespace placegraph::mapping {
namespace {

constexpr size_t kMaxWaitingClosures = 256;

void Advance(std::optional<uint64_t>& through, uint64_t keyframe_id) {
  if (!through || keyframe_id > *through) through = keyframe_id;
}

}  // namespace

Status SampleSequencerOptions::Validate() const {
  if (max_wait_keyframes < 0) return InvalidArgument("max_wait_keyframes must be >= 0");
  if (stream_jitter_keyframes < 0) return InvalidArgument("stream_jitter_keyframes must be >= 0");
  if (watermark_ns < 0) return InvalidArgument("watermark_ns must be >= 0");
  if (startup_ns < 0) return InvalidArgument("startup_ns must be >= 0");
  if (silence.count() < 0) return InvalidArgument("silence must be >= 0 ms");
  if (max_held_keyframes < 1) return InvalidArgument("max_held_keyframes must be >= 1");
  if (max_held_per_keyframe < 1) return InvalidArgument("max_held_per_keyframe must be >= 1");
  return Status::Ok();
}

SampleSequencer::SampleSequencer(const SampleSequencerOptions& options) : options_(options) {
  assert(options.Validate().ok());
}

bool SampleSequencer::Released(const std::string& robot, uint64_t keyframe_id) const {
  const auto it = robots_.find(robot);
  return it != robots_.end() && it->second.released && keyframe_id <= *it->second.released;
}

template <typename T>
bool SampleSequencer::Hold(const std::string& robot, uint64_t keyframe_id, std::vector<T> KeyframeSlot::*held,
                           T& sample) {
  if (Released(robot, keyframe_id)) return false;
  std::vector<T>& kept = robots_[robot].slots[keyframe_id].*held;
  if (kept.size() == options_.max_held_per_keyframe) return false;
  kept.push_back(std::move(sample));
  return true;
}

std::vector<SampleSequencer::Sample> SampleSequencer::Add(Sample sample, std::optional<Clock::time_point> arrived) {
  std::vector<Sample> out;
  if (arrived) {
    now_ = now_ ? std::max(*now_, *arrived) : *arrived;
    const std::string& robot_id = std::visit([](const auto& s) -> const std::string& { return s.robot_id; }, sample);
    robots_[robot_id].heard = now_;
  }
  if (auto* keyframe = std::get_if<core::Keyframe>(&sample)) {
    RobotQueue& robot = robots_[keyframe->robot_id];
    KeyframeSlot* slot = nullptr;
    if (!Released(keyframe->robot_id, keyframe->keyframe_id)) slot = &robot.slots[keyframe->keyframe_id];
    if (slot == nullptr || slot->keyframe) {
      out.push_back(std::move(sample));  // an old or repeated id: the segmenter ignores it
      return out;
    }
    if (!robot.newest_stamp_ns || keyframe->stamp_ns > *robot.newest_stamp_ns) robot.newest_stamp_ns = keyframe->stamp_ns;
    if (!first_stamp_ns_ || keyframe->stamp_ns < *first_stamp_ns_) first_stamp_ns_ = keyframe->stamp_ns;
    if (!newest_stamp_ns_ || keyframe->stamp_ns > *newest_stamp_ns_) newest_stamp_ns_ = keyframe->stamp_ns;
    slot->keyframe = std::move(*keyframe);
    ++held_keyframes_;
  } else if (auto* detections = std::get_if<core::DetectionSet>(&sample)) {
    Advance(robots_[detections->robot_id].detections_through, detections->keyframe_id);
    if (!Hold(detections->robot_id, detections->keyframe_id, &KeyframeSlot::detections, *detections)) {
      out.push_back(std::move(sample));
      return out;
    }
  } else if (auto* scan = std::get_if<core::Scan>(&sample)) {
    if (scan->keyframe_id != 0) Advance(robots_[scan->robot_id].scans_through, scan->keyframe_id);
    if (scan->keyframe_id == 0 || !Hold(scan->robot_id, scan->keyframe_id, &KeyframeSlot::scans, *scan)) {
      out.push_back(std::move(sample));
      return out;
    }
  } else if (auto* vector = std::get_if<core::CategoryVector>(&sample)) {
    if (!Hold(vector->robot_id, vector->keyframe_id, &KeyframeSlot::vectors, *vector)) {
      out.push_back(std::move(sample));
      return out;
    }
  } else {
    auto& closure = std::get<core::LoopClosure>(sample);
    // It goes just before its robot's next keyframe: a robot sends it with the keyframe it closes
    // at, so it has come by then, whatever the topics' interleaving.
    if (Released(closure.robot_id, closure.keyframe_id + 1)) {
      out.push_back(std::move(sample));
      return out;
    }
    if (closures_.size() == kMaxWaitingClosures) {
      out.emplace_back(std::move(closures_.front()));
      closures_.pop_front();
    }
    closures_.push_back(std::move(closure));
  }
  Release(/*draining=*/false, out);
  return out;
}

bool SampleSequencer::empty() const {
  if (!closures_.empty()) return false;
  for (const auto& [id, robot] : robots_) {
    if (!robot.slots.empty()) return false;
  }
  return true;
}

std::vector<SampleSequencer::Sample> SampleSequencer::Drain() {
  std::vector<Sample> out;
  Release(/*draining=*/true, out);
  return out;
}

std::optional<uint64_t> SampleSequencer::ReadyHead(const RobotQueue& robot, bool draining) const {
  for (auto it = robot.slots.begin(); it != robot.slots.end(); ++it) {
    if (!it->second.keyframe) continue;
    const KeyframeSlot& head = it->second;
    const uint64_t jitter = static_cast<uint64_t>(options_.stream_jitter_keyframes);
    const auto passed = [&](const std::optional<uint64_t>& through) { return through && *through >= it->first + jitter; };
    const bool detections = !head.detections.empty() || passed(robot.detections_through);
    const bool scans = !head.scans.empty() || passed(robot.scans_through);
    if (draining || (detections && scans)) return it->first;
    int later = 0;
    for (auto next = std::next(it); next != robot.slots.end(); ++next) later += next->second.keyframe ? 1 : 0;
    return later >= options_.max_wait_keyframes ? std::optional(it->first) : std::nullopt;
  }
  return std::nullopt;
}

void SampleSequencer::Release(bool draining, std::vector<Sample>& out) {
  while (true) {
    // The robot whose next keyframe is the oldest, (stamp, robot id), ready or not.
    RobotQueue* first = nullptr;
    std::optional<std::tuple<int64_t, std::string, uint64_t>> oldest;
    for (auto& [id, robot] : robots_) {
      for (const auto& [keyframe_id, slot] : robot.slots) {
        if (!slot.keyframe) continue;
        const auto key = std::make_tuple(slot.keyframe->stamp_ns, id, keyframe_id);
        if (!oldest || key < *oldest) {
          oldest = key;
          first = &robot;
        }
        break;
      }
    }
    if (first == nullptr) break;
    const auto& [stamp, robot_id, keyframe_id] = *oldest;
    const bool overflow = held_keyframes_ > options_.max_held_keyframes;
    bool may_go = draining || overflow;
    if (!may_go && ReadyHead(*first, false) == keyframe_id) {
      // No robot without a held keyframe may still send an older one, unless it is late; at the
      // start, a robot not heard from yet may.
      may_go = stamp - *first_stamp_ns_ >= options_.startup_ns || *newest_stamp_ns_ - stamp >= options_.startup_ns;
      for (const auto& [id, robot] : robots_) {
        if (&robot == first || !robot.newest_stamp_ns) continue;
        const bool holds = std::any_of(robot.slots.begin(), robot.slots.end(),
                                       [](const auto& s) { return s.second.keyframe.has_value(); });
        if (holds) continue;  // its held keyframes are newer, or it would be `first`
        const int64_t newest = *robot.newest_stamp_ns;
        const bool sending = options_.silence.count() > 0 && robot.heard && *now_ - *robot.heard < options_.silence;
        if (newest < stamp && (newest >= stamp - options_.watermark_ns || sending)) may_go = false;
      }
    }
    if (!may_go) break;
    ReleaseKeyframe(*first, keyframe_id, out);
  }
  // Detections and scans of keyframes that never came: ids below a robot's newest released one,
  // and the oldest when a robot holds more slots than max_held_keyframes (it sends no keyframes).
  for (auto& [id, robot] : robots_) {
    for (auto it = robot.slots.begin(); it != robot.slots.end();) {
      const bool orphan = !it->second.keyframe && (draining || (robot.released && it->first <= *robot.released) ||
                                                   robot.slots.size() > options_.max_held_keyframes);
      if (!orphan) {
        ++it;
        continue;
      }
      for (auto& d : it->second.detections) out.emplace_back(std::move(d));
      for (auto& s : it->second.scans) out.emplace_back(std::move(s));
      for (auto& v : it->second.vectors) out.emplace_back(std::move(v));
      it = robot.slots.erase(it);
    }
  }
  ReleaseClosures(draining, out);
}

void SampleSequencer::ReleaseKeyframe(RobotQueue& robot, uint64_t id, std::vector<Sample>& out) {
  auto it = robot.slots.find(id);
  assert(it != robot.slots.end() && it->second.keyframe);
  // The robot's loop closures at earlier keyframes whose matched keyframe went already.
  const std::string& robot_id = it->second.keyframe->robot_id;
  for (auto c = closures_.begin(); c != closures_.end();) {
    if (c->robot_id == robot_id && c->keyframe_id < id && Released(c->matched_robot_id, c->matched_keyframe_id)) {
      out.emplace_back(std::move(*c));
      c = closures_.erase(c);
    } else {
      ++c;
    }
  }
  out.emplace_back(std::move(*it->second.keyframe));
  for (auto& d : it->second.detections) out.emplace_back(std::move(d));
  for (auto& s : it->second.scans) out.emplace_back(std::move(s));
  for (auto& v : it->second.vectors) out.emplace_back(std::move(v));
  robot.slots.erase(it);
  robot.released = id;
  --held_keyframes_;
}

void SampleSequencer::ReleaseClosures(bool draining, std::vector<Sample>& out) {
  // Only those whose robot's next keyframe went already (the matched one was not released then).
  for (auto it = closures_.begin(); it != closures_.end();) {
    if (draining || (Released(it->robot_id, it->keyframe_id + 1) &&
                     Released(it->matched_robot_id, it->matched_keyframe_id))) {
      out.emplace_back(std::move(*it));
      it = closures_.erase(it);
    } else {
      ++it;
    }
  }
}

}  // namespace placegraph::mapping
