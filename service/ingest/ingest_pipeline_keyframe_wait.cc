// IngestPipeline's samples that wait for their keyframe: detections, scans and loop closures
// accepted once it is known, held (bounded) before, settled when it comes or the robot moves past.
#include <utility>

#include "service/ingest/ingest_pipeline.h"

#include "service/core/utf8.h"

namespace placegraph::ingest {
void IngestPipeline::SettleHeldLocked(const RobotKey& key, uint64_t accepted_id,
                                      std::vector<core::Reject>* rejects) {
  for (HeldSample& held : held_.TakeUpTo(key.first, key.second, accepted_id)) {
    const bool arrived = held.keyframe_id == accepted_id || KeyframeKnownLocked(key, held.keyframe_id);
    SettleLocked(std::move(held), arrived, rejects);
  }
}

void IngestPipeline::SettleLocked(HeldSample held, bool keyframe_arrived,
                                  std::vector<core::Reject>* rejects) {
  const core::SampleKind kind = KindOf(held.payload);
  const uint64_t sample_id = SampleIdOf(held);
  const std::string sender = SenderOf(held);
  std::optional<Rejection> refusal;
  if (!keyframe_arrived) {
    // The robot moved past this keyframe without it arriving (or it did not come in time).
    refusal = Rejection{core::RejectReason::kUnknownKeyframe,
                        "keyframe " + std::to_string(held.keyframe_id) + " was never received"};
  } else if (auto* d = std::get_if<core::DetectionSet>(&held.payload)) {
    refusal = AcceptDetectionsLocked(std::move(*d));
  } else if (auto* scan = std::get_if<core::Scan>(&held.payload)) {
    refusal = AcceptScanLocked(std::move(*scan));
  } else if (auto* vector = std::get_if<core::CategoryVector>(&held.payload)) {
    refusal = AcceptCategoryVectorLocked(std::move(*vector));
  } else {
    refusal = AcceptLoopClosureLocked(std::get<core::LoopClosure>(std::move(held.payload)));
  }
  if (refusal) {
    rejects->push_back({held.map_id, sender, kind, sample_id, refusal->reason,
                        std::move(refusal->message)});
  }
}

Status IngestPipeline::EnqueueDetectionsLocked(core::DetectionSet detections) {
  std::optional<core::DetectionSet> copy;
  if (on_accepted_) copy = detections;
  const std::string map_id = detections.map_id;
  Status s = store_->EnqueueDetections(std::move(detections));
  if (s.ok() && copy) on_accepted_(map_id, std::move(*copy));
  return s;
}

std::optional<uint64_t> IngestPipeline::AcceptedDetectionsLocked(const KeyframeKey& key) {
  if (auto it = recent_detections_.find(key); it != recent_detections_.end()) return it->second.digest;
  const auto& [map_id, robot_id, keyframe_id] = key;
  const RobotKey robot{map_id, robot_id};
  auto state = robots_.find(robot);
  // Only a committed keyframe can have committed detections.
  if (state == robots_.end() || keyframe_id > state->second.last_committed ||
      state->second.pending.count(keyframe_id)) {
    return std::nullopt;
  }
  auto stored = store_->LoadDetections(map_id, core::KeyframeRef{robot_id, keyframe_id});
  if (!stored.ok()) return std::nullopt;  // kNotFound: none stored
  return DigestOf(stored->detections);
}

std::optional<Rejection> IngestPipeline::AcceptDetectionsLocked(core::DetectionSet detections) {
  const KeyframeKey key{detections.map_id, detections.robot_id, detections.keyframe_id};
  const uint64_t digest = DigestOf(detections.detections);
  if (std::optional<uint64_t> accepted = AcceptedDetectionsLocked(key)) {
    if (*accepted == digest) return std::nullopt;  // a replay (robot or service restarted)
    return Rejection{core::RejectReason::kDuplicateDetections,
                     "keyframe " + std::to_string(detections.keyframe_id) +
                         " already has a different detection set (the first one stands)"};
  }
  if (Status s = EnqueueDetectionsLocked(std::move(detections)); !s.ok()) {
    return Rejection{core::RejectReason::kOverloaded, s.message()};
  }
  recent_detections_[key] = {digest, clock_()};
  return std::nullopt;
}

std::optional<Rejection> IngestPipeline::AcceptScanLocked(core::Scan scan) {
  // Only a scan taken at a keyframe tells the segmenter anything (a doorway between keyframes).
  std::optional<core::Scan> copy;
  if (on_accepted_ && scan.keyframe_id != 0) copy = scan;
  const std::string map_id = scan.map_id;
  if (Status s = store_->EnqueueScan(std::move(scan)); !s.ok()) {
    return Rejection{core::RejectReason::kOverloaded, s.message()};
  }
  if (copy) on_accepted_(map_id, std::move(*copy));
  return std::nullopt;
}

std::optional<Rejection> IngestPipeline::AcceptLoopClosureLocked(core::LoopClosure loop_closure) {
  const RobotKey matched{loop_closure.map_id, loop_closure.matched_robot_id};
  if (!KeyframeKnownLocked(matched, loop_closure.matched_keyframe_id)) {
    // Another robot's keyframe travels on its own writer and may come later: wait for it too,
    // unless that robot already moved past it.
    if (!KeyframeMissedLocked(matched, loop_closure.matched_keyframe_id)) {
      const uint64_t matched_id = loop_closure.matched_keyframe_id;
      return HoldLocked(matched.first, matched.second, matched_id, std::move(loop_closure));
    }
    return Rejection{core::RejectReason::kUnknownKeyframe,
                     "matched keyframe " + std::to_string(loop_closure.matched_keyframe_id) +
                         " of robot '" + core::EscapeText(loop_closure.matched_robot_id) +
                         "' was never received"};
  }
  std::optional<core::LoopClosure> copy;
  if (on_accepted_) copy = loop_closure;
  const std::string map_id = loop_closure.map_id;
  if (Status s = store_->EnqueueLoopClosure(std::move(loop_closure)); !s.ok()) {
    return Rejection{core::RejectReason::kOverloaded, s.message()};
  }
  if (copy) on_accepted_(map_id, std::move(*copy));
  return std::nullopt;
}

std::optional<Rejection> IngestPipeline::AcceptCategoryVectorLocked(core::CategoryVector vector) {
  std::optional<core::CategoryVector> copy;
  if (on_accepted_) copy = vector;
  const std::string map_id = vector.map_id;
  if (Status s = store_->EnqueueCategoryVector(std::move(vector)); !s.ok()) {
    return Rejection{core::RejectReason::kOverloaded, s.message()};
  }
  if (copy) on_accepted_(map_id, std::move(*copy));
  return std::nullopt;
}

bool IngestPipeline::KeyframeMissedLocked(const RobotKey& key, uint64_t keyframe_id) {
  auto it = robots_.find(key);
  return it != robots_.end() && keyframe_id <= it->second.highest_accepted &&
         !KeyframeKnownLocked(key, keyframe_id);
}

std::optional<Rejection> IngestPipeline::HoldLocked(const std::string& map_id,
                                                    const std::string& robot_id,
                                                    uint64_t keyframe_id, HeldPayload payload) {
  // `robot_id` is the robot whose keyframe the sample waits for.
  if (KeyframeMissedLocked({map_id, robot_id}, keyframe_id)) {
    return Rejection{core::RejectReason::kUnknownKeyframe,
                     "keyframe " + std::to_string(keyframe_id) + " was never received"};
  }
  const std::string bounds = "at most " + std::to_string(options_.max_pending.samples_per_robot) +
                             " or " + std::to_string(options_.max_pending.bytes_per_robot >> 20) +
                             " MiB per robot, " + std::to_string(options_.max_pending.samples) +
                             " or " + std::to_string(options_.max_pending.bytes >> 20) + " MiB in all";
  HoldOutcome outcome = held_.Hold({map_id, robot_id, keyframe_id, clock_(), std::move(payload)});
  // The oldest samples let go for this one are refused at the next Tick, outside the lock.
  for (const HeldSample& released : outcome.released) {
    released_.push_back({released.map_id, SenderOf(released), KindOf(released.payload),
                         SampleIdOf(released), core::RejectReason::kOverloaded,
                         "released while waiting for keyframe " +
                             std::to_string(released.keyframe_id) +
                             ": newer samples of its robot needed the room (" + bounds + ")"});
  }
  if (!outcome.held) {
    return Rejection{core::RejectReason::kOverloaded,
                     "larger than what may wait for a keyframe (" + bounds + ")"};
  }
  return std::nullopt;
}

}  // namespace placegraph::ingest
