#include "service/ingest/ingest_pipeline.h"

#include <chrono>
#include <tuple>
#include <utility>

namespace placegraph::ingest {
namespace {

// Reject messages travel in a string<256>.
std::string Clip(std::string s) {
  if (s.size() > 256) s.resize(256);
  return s;
}

// Counted under an id the wire can carry, even when the robot's own id is what was wrong.
std::string CountableId(const std::string& id) {
  if (id.empty()) return "(empty)";
  return id.size() > 64 ? id.substr(0, 61) + "..." : id;
}

}  // namespace

Status IngestOptions::Validate() const {
  if (Status s = validation.Validate(); !s.ok()) return InvalidArgument("validation." + s.message());
  if (max_pending_detections == 0) return InvalidArgument("max_pending_detections must be > 0");
  if (ack_min_interval_ns < 0) return InvalidArgument("ack_min_interval_ns must be >= 0");
  if (ack_heartbeat_ns <= 0) return InvalidArgument("ack_heartbeat_ns must be > 0");
  if (active_robot_ns <= 0) return InvalidArgument("active_robot_ns must be > 0");
  return Status::Ok();
}

IngestPipeline::IngestPipeline(IngestOptions options, storage::MapStoreInterface* store,
                               RejectSink on_reject, AckSink on_ack, Clock clock,
                               AcceptedSink on_accepted)
    : options_(std::move(options)),
      store_(store),
      on_reject_(std::move(on_reject)),
      on_ack_(std::move(on_ack)),
      clock_(std::move(clock)),
      on_accepted_(std::move(on_accepted)) {}

Status IngestPipeline::Start() {
  auto maps = store_->ListMaps();
  if (!maps.ok()) return maps.status();
  auto progress = store_->ListRobotProgress();
  if (!progress.ok()) return progress.status();
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& m : *maps) maps_.insert(m.map_id);
  for (const auto& p : *progress) {
    RobotState& s = robots_[{p.map_id, p.robot_id}];
    s.highest_accepted = s.last_committed = p.last_keyframe_id;
    s.stored = p.keyframes_stored;
  }
  accepting_ = true;
  return Status::Ok();
}

void IngestPipeline::StopIntake() {
  std::lock_guard<std::mutex> lock(mutex_);
  accepting_ = false;
}

void IngestPipeline::Refuse(const std::string& map_id, const std::string& robot_id,
                            core::SampleKind kind, uint64_t sample_id, Rejection rejection) {
  statistics_.RecordRejected(CountableId(map_id), CountableId(robot_id), rejection.reason, clock_());
  core::Reject r;
  r.map_id = CountableId(map_id);
  r.robot_id = CountableId(robot_id);
  r.kind = kind;
  r.sample_id = sample_id;
  r.reason = rejection.reason;
  r.message = Clip(std::string(core::SampleKindName(kind)) + " " + std::to_string(sample_id) +
                   " refused: " + rejection.message);
  on_reject_(r);
}

std::optional<Rejection> IngestPipeline::EnsureMapLocked(const std::string& map_id) {
  if (maps_.count(map_id)) return std::nullopt;
  if (!options_.auto_create_maps) {
    return Rejection{core::RejectReason::kUnknownMap,
                     "map '" + map_id + "' does not exist (create it with `placegraph map create`)"};
  }
  Status s = store_->CreateMap(map_id);
  if (!s.ok() && s.code() != ErrorCode::kAlreadyExists) {
    return Rejection{core::RejectReason::kOverloaded, "could not create map: " + s.message()};
  }
  maps_.insert(map_id);
  return std::nullopt;
}

bool IngestPipeline::KeyframeKnownLocked(const RobotKey& key, uint64_t keyframe_id) {
  auto it = robots_.find(key);
  if (it == robots_.end() || keyframe_id > it->second.highest_accepted) return false;
  if (it->second.pending.count(keyframe_id)) return true;
  if (keyframe_id > it->second.last_committed) return false;
  auto stored = store_->HasKeyframe(key.first, key.second, keyframe_id);
  return stored.ok() && *stored;
}

core::Ack IngestPipeline::AckLocked(const RobotKey& key, RobotState& state, int64_t now_ns) {
  state.last_ack_ns = now_ns;
  state.ack_due = false;
  return core::Ack{key.first, key.second, state.last_committed, state.stored};
}

void IngestPipeline::OnKeyframe(core::Keyframe keyframe) {
  const uint64_t id = keyframe.keyframe_id;
  const std::string map_id = keyframe.map_id, robot_id = keyframe.robot_id;
  if (auto r = ValidateKeyframe(keyframe, options_.validation)) {
    return Refuse(map_id, robot_id, core::SampleKind::kKeyframe, id, *r);
  }
  std::optional<Rejection> refusal;
  std::optional<core::Ack> ack;
  std::vector<core::Reject> stale_detections;
  const int64_t now = clock_();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if ((refusal = IntakeRefusalLocked(map_id))) {
    } else {
      const RobotKey key{map_id, robot_id};
      RobotState& state = robots_[key];
      state.last_sample_ns = now;
      if (id <= state.highest_accepted) {
        if (state.pending.count(id)) {
          // A replay of a queued keyframe: its ack follows the commit.
        } else if (KeyframeKnownLocked(key, id)) {
          // A replay of a committed keyframe (robot or service restarted): acknowledge again.
          if (now - state.last_ack_ns >= options_.ack_min_interval_ns) {
            ack = AckLocked(key, state, now);
          } else {
            state.ack_due = true;
          }
        } else {
          refusal = Rejection{core::RejectReason::kKeyframeIdRegression,
                              "keyframe id " + std::to_string(id) + " is lower than " +
                                  std::to_string(state.highest_accepted) +
                                  ", already accepted for this robot"};
        }
      } else {
        std::optional<core::Keyframe> copy;
        if (on_accepted_) copy = keyframe;
        if (Status s = store_->EnqueueKeyframe(std::move(keyframe)); !s.ok()) {
          refusal = Rejection{core::RejectReason::kOverloaded, s.message()};
        } else if (copy) {
          on_accepted_(map_id, std::move(*copy));
        }
      }
      if (!refusal && id > state.highest_accepted) {
        state.highest_accepted = id;
        state.pending.insert(id);
        statistics_.RecordAccepted(key.first, key.second, now);
        SettlePendingDetectionsLocked(key, id, &stale_detections);
      }
    }
  }
  if (refusal) Refuse(map_id, robot_id, core::SampleKind::kKeyframe, id, *refusal);
  for (auto& r : stale_detections) {
    Refuse(r.map_id, r.robot_id, core::SampleKind::kDetections, r.sample_id,
           Rejection{r.reason, r.message});
  }
  if (ack) on_ack_(*ack);
}

void IngestPipeline::SettlePendingDetectionsLocked(const RobotKey& key, uint64_t accepted_id,
                                                   std::vector<core::Reject>* rejects) {
  auto it = pending_detections_.lower_bound({key.first, key.second, 0});
  while (it != pending_detections_.end() && std::get<0>(it->first) == key.first &&
         std::get<1>(it->first) == key.second && std::get<2>(it->first) <= accepted_id) {
    const uint64_t kf = std::get<2>(it->first);
    if (kf == accepted_id || KeyframeKnownLocked(key, kf)) {
      if (Status s = EnqueueDetectionsLocked(std::move(it->second)); !s.ok()) {
        rejects->push_back({key.first, key.second, core::SampleKind::kDetections, kf,
                            core::RejectReason::kOverloaded, s.message()});
      }
    } else {
      // The robot moved past this keyframe without it arriving: it never will.
      rejects->push_back({key.first, key.second, core::SampleKind::kDetections, kf,
                          core::RejectReason::kUnknownKeyframe,
                          "keyframe " + std::to_string(kf) + " was never received"});
    }
    it = pending_detections_.erase(it);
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

void IngestPipeline::OnDetections(core::DetectionSet detections) {
  const uint64_t id = detections.keyframe_id;
  if (auto r = ValidateDetections(detections, options_.validation)) {
    return Refuse(detections.map_id, detections.robot_id, core::SampleKind::kDetections, id, *r);
  }
  std::optional<Rejection> refusal;
  const std::string map_id = detections.map_id, robot_id = detections.robot_id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const RobotKey key{map_id, robot_id};
    if ((refusal = IntakeRefusalLocked(map_id))) {
    } else if (KeyframeKnownLocked(key, id)) {
      if (Status s = EnqueueDetectionsLocked(std::move(detections)); !s.ok()) {
        refusal = Rejection{core::RejectReason::kOverloaded, s.message()};
      }
    } else if (auto it = robots_.find(key); it != robots_.end() && id <= it->second.highest_accepted) {
      refusal = Rejection{core::RejectReason::kUnknownKeyframe,
                          "keyframe " + std::to_string(id) + " was never received"};
    } else if (pending_detections_.size() >= options_.max_pending_detections) {
      refusal = Rejection{core::RejectReason::kOverloaded, "too many detections wait for keyframes"};
    } else {
      // Arrived before its keyframe (separate topics): held until the keyframe comes.
      pending_detections_[{map_id, robot_id, id}] = std::move(detections);
    }
  }
  if (refusal) Refuse(map_id, robot_id, core::SampleKind::kDetections, id, *refusal);
}

void IngestPipeline::OnScan(core::Scan scan) {
  const uint64_t id = scan.scan_id;
  if (auto r = ValidateScan(scan, options_.validation)) {
    return Refuse(scan.map_id, scan.robot_id, core::SampleKind::kScan, id, *r);
  }
  const std::string map_id = scan.map_id, robot_id = scan.robot_id;
  // Only a scan taken at a keyframe tells the segmenter anything (a doorway between keyframes).
  std::optional<core::Scan> copy;
  if (on_accepted_ && scan.keyframe_id != 0) copy = scan;
  AcceptUnordered(
      map_id, robot_id, core::SampleKind::kScan, id, [&] { return store_->EnqueueScan(std::move(scan)); },
      [&] {
        if (copy) on_accepted_(map_id, std::move(*copy));
      });
}

void IngestPipeline::OnLoopClosure(core::LoopClosure loop_closure) {
  const uint64_t id = loop_closure.keyframe_id;
  if (auto r = ValidateLoopClosure(loop_closure, options_.validation)) {
    return Refuse(loop_closure.map_id, loop_closure.robot_id, core::SampleKind::kLoopClosure, id, *r);
  }
  const std::string map_id = loop_closure.map_id, robot_id = loop_closure.robot_id;
  std::optional<core::LoopClosure> copy;
  if (on_accepted_) copy = loop_closure;
  AcceptUnordered(
      map_id, robot_id, core::SampleKind::kLoopClosure, id,
      [&] { return store_->EnqueueLoopClosure(std::move(loop_closure)); },
      [&] {
        if (copy) on_accepted_(map_id, std::move(*copy));
      });
}

void IngestPipeline::AcceptUnordered(const std::string& map_id, const std::string& robot_id,
                                     core::SampleKind kind, uint64_t id,
                                     const std::function<Status()>& enqueue,
                                     const std::function<void()>& on_queued) {
  std::optional<Rejection> refusal;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!(refusal = IntakeRefusalLocked(map_id))) {
      if (Status s = enqueue(); !s.ok()) {
        refusal = Rejection{core::RejectReason::kOverloaded, s.message()};
      } else if (on_queued) {
        on_queued();
      }
    }
  }
  if (refusal) Refuse(map_id, robot_id, kind, id, *refusal);
}

std::optional<Rejection> IngestPipeline::IntakeRefusalLocked(const std::string& map_id) {
  if (!accepting_) return Rejection{core::RejectReason::kOverloaded, "service is shutting down; retry"};
  return EnsureMapLocked(map_id);
}

void IngestPipeline::OnCommitted(const storage::CommittedBatch& batch) {
  std::vector<core::Ack> acks;
  const int64_t now = clock_();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& p : batch.robots) {
      const RobotKey key{p.map_id, p.robot_id};
      RobotState& state = robots_[key];
      state.last_committed = std::max(state.last_committed, p.last_keyframe_id);
      state.highest_accepted = std::max(state.highest_accepted, state.last_committed);
      state.stored = p.keyframes_stored;
      state.pending.erase(state.pending.begin(), state.pending.upper_bound(state.last_committed));
      acks.push_back(AckLocked(key, state, now));
    }
  }
  for (const auto& a : acks) on_ack_(a);
}

void IngestPipeline::Tick() {
  std::vector<core::Ack> acks;
  const int64_t now = clock_();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool heartbeat = now - last_heartbeat_ns_ >= options_.ack_heartbeat_ns;
    if (heartbeat) last_heartbeat_ns_ = now;
    for (auto& [key, state] : robots_) {
      const bool active = now - state.last_sample_ns < options_.active_robot_ns;
      // Heartbeats repair acks lost on a VOLATILE topic (a robot that matched late).
      if (state.ack_due || (heartbeat && active && state.last_committed > 0)) {
        acks.push_back(AckLocked(key, state, now));
      }
    }
  }
  for (const auto& a : acks) on_ack_(a);
}

Status IngestPipeline::CreateMap(const std::string& map_id) {
  if (auto r = ValidateIds(map_id, "robot", options_.validation)) return InvalidArgument(r->message);
  std::lock_guard<std::mutex> lock(mutex_);
  if (maps_.count(map_id)) return Status(ErrorCode::kAlreadyExists, "map '" + map_id + "' exists");
  Status s = store_->CreateMap(map_id);
  if (s.ok() || s.code() == ErrorCode::kAlreadyExists) maps_.insert(map_id);
  return s;
}

core::MapQueryReply IngestPipeline::StatusReply() const {
  const int64_t now = clock_();
  IngestStatistics::Snapshot snapshot = statistics_.TakeSnapshot(now);
  core::MapQueryReply reply;
  reply.keyframes_total = snapshot.keyframes_total;
  reply.rejects_total = snapshot.rejects_total;
  reply.reject_counts = std::move(snapshot.reject_counts);
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<RobotKey, core::RobotStatus> merged;
  for (auto& r : snapshot.robots) merged[{r.map_id, r.robot_id}] = std::move(r);
  for (const auto& [key, state] : robots_) {
    core::RobotStatus& r = merged[key];
    r.map_id = key.first;
    r.robot_id = key.second;
    r.keyframes_stored = state.stored;
    r.last_keyframe_id = state.last_committed;
  }
  // The pipeline's clock is monotonic; clients want wall time.
  const int64_t wall_now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                               std::chrono::system_clock::now().time_since_epoch())
                               .count();
  for (auto& [key, r] : merged) {
    if (r.last_seen_ns != 0) r.last_seen_ns = wall_now - (now - r.last_seen_ns);
    reply.robots.push_back(std::move(r));
  }
  return reply;
}

}  // namespace placegraph::ingest
