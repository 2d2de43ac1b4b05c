#include "service/ingest/ingest_pipeline.h"

#include <chrono>
#include <tuple>
#include <utility>

#include "service/core/utf8.h"
#include "service/mapping/place_category_filter.h"

namespace placegraph::ingest {
namespace {

// Reject messages travel in a string<256>.
std::string Clip(std::string s) {
  if (s.size() > 256) s.resize(256);
  return s;
}

// Counted under an id the wire can carry, even when the robot's own id is what was wrong: a
// refused id is escaped (no NUL or control byte goes back out) and cut to 64 bytes.
std::string CountableId(const std::string& id) {
  if (id.empty()) return "(empty)";
  std::string printable = core::EscapeText(id);
  if (printable.size() <= 64) return printable;
  size_t cut = 61;
  // Never split a UTF-8 sequence: back up to the start of one.
  while (cut > 0 && (static_cast<unsigned char>(printable[cut]) & 0xC0) == 0x80) --cut;
  return printable.substr(0, cut) + "...";
}

}  // namespace

Status IngestOptions::Validate() const {
  if (Status s = validation.Validate(); !s.ok()) return InvalidArgument("validation." + s.message());
  if (max_pending.samples == 0 || max_pending.samples_per_robot == 0 || max_pending.bytes == 0 ||
      max_pending.bytes_per_robot == 0) {
    return InvalidArgument("max_pending bounds must be > 0");
  }
  if (max_keyframe_wait.count() <= 0) return InvalidArgument("max_keyframe_wait must be > 0");
  if (recent_detections_ns <= 0) return InvalidArgument("recent_detections_ns must be > 0");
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
      on_accepted_(std::move(on_accepted)),
      held_(options_.max_pending) {}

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

void IngestPipeline::RefuseAll(const std::vector<core::Reject>& rejects) {
  for (const core::Reject& r : rejects) {
    Refuse(r.map_id, r.robot_id, r.kind, r.sample_id, Rejection{r.reason, r.message});
  }
}

void IngestPipeline::SendAcks(const std::vector<core::Ack>& acks) {
  std::lock_guard<std::mutex> lock(ack_mutex_);
  for (const core::Ack& a : acks) {
    auto& sent = acked_[{a.map_id, a.robot_id}];
    const std::pair<uint64_t, uint64_t> progress{a.last_keyframe_id, a.keyframes_stored};
    // Made earlier on another thread and overtaken by a later one: the robot knows more already.
    if (progress < sent) continue;
    sent = progress;
    on_ack_(a);
  }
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
      state.last_keyframe_ns = now;  // a replay too: the robot is sending keyframes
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
        SettleHeldLocked(key, id, &stale_detections);
      }
    }
  }
  if (refusal) Refuse(map_id, robot_id, core::SampleKind::kKeyframe, id, *refusal);
  RefuseAll(stale_detections);
  if (ack) SendAcks({*ack});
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
      refusal = AcceptDetectionsLocked(std::move(detections));
    } else if (const core::DetectionSet* held = held_.FindDetections(map_id, robot_id, id)) {
      if (DigestOf(held->detections) != DigestOf(detections.detections)) {
        refusal = Rejection{core::RejectReason::kDuplicateDetections,
                            "keyframe " + std::to_string(id) +
                                " already has a different detection set waiting (the first one stands)"};
      }
    } else {
      // Arrived before its keyframe (separate topics): held until the keyframe comes.
      refusal = HoldLocked(map_id, robot_id, id, std::move(detections));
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
  std::optional<Rejection> refusal;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const uint64_t keyframe_id = scan.keyframe_id;
    if ((refusal = IntakeRefusalLocked(map_id))) {
    } else if (keyframe_id == 0 || KeyframeKnownLocked({map_id, robot_id}, keyframe_id)) {
      refusal = AcceptScanLocked(std::move(scan));
    } else {
      refusal = HoldLocked(map_id, robot_id, keyframe_id, std::move(scan));
    }
  }
  if (refusal) Refuse(map_id, robot_id, core::SampleKind::kScan, id, *refusal);
}

void IngestPipeline::OnLoopClosure(core::LoopClosure loop_closure) {
  const uint64_t id = loop_closure.keyframe_id;
  if (auto r = ValidateLoopClosure(loop_closure, options_.validation)) {
    return Refuse(loop_closure.map_id, loop_closure.robot_id, core::SampleKind::kLoopClosure, id, *r);
  }
  const std::string map_id = loop_closure.map_id, robot_id = loop_closure.robot_id;
  std::optional<Rejection> refusal;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if ((refusal = IntakeRefusalLocked(map_id))) {
    } else if (KeyframeKnownLocked({map_id, robot_id}, id)) {
      refusal = AcceptLoopClosureLocked(std::move(loop_closure));
    } else {
      refusal = HoldLocked(map_id, robot_id, id, std::move(loop_closure));
    }
  }
  if (refusal) Refuse(map_id, robot_id, core::SampleKind::kLoopClosure, id, *refusal);
}

void IngestPipeline::OnCategoryVector(core::CategoryVector vector) {
  const uint64_t id = vector.keyframe_id;
  const std::string map_id = vector.map_id, robot_id = vector.robot_id;
  // Ids first, as for every sample (an auto-created map must have a good id); the vector's length
  // is checked against its map's list once the map is known.
  std::optional<Rejection> refusal = ValidateIds(map_id, robot_id, options_.validation);
  if (refusal) return Refuse(map_id, robot_id, core::SampleKind::kCategoryVector, id, *refusal);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if ((refusal = IntakeRefusalLocked(map_id))) {
    } else if ((refusal = ValidateCategoryVector(vector, CategoryCountLocked(map_id), options_.validation))) {
    } else if (KeyframeKnownLocked({map_id, robot_id}, id)) {
      refusal = AcceptCategoryVectorLocked(std::move(vector));
    } else {
      refusal = HoldLocked(map_id, robot_id, id, std::move(vector));
    }
  }
  if (refusal) Refuse(map_id, robot_id, core::SampleKind::kCategoryVector, id, *refusal);
}

size_t IngestPipeline::CategoryCountLocked(const std::string& map_id) {
  if (auto it = category_counts_.find(map_id); it != category_counts_.end()) return it->second;
  Result<core::MapCategories> categories = store_->LoadMapCategories(map_id);
  if (!categories.ok()) return 0;  // every vector is refused, and the store is asked again
  return category_counts_[map_id] = mapping::CategoryNamesOf(*categories).size();
}

void IngestPipeline::OnUndecodable(const core::UndecodableSample& sample) {
  statistics_.RecordUndecodable(sample, clock_());
  if (sample.robot_id.empty()) return;  // nobody to tell
  Refuse(sample.map_id, sample.robot_id, sample.kind, 0,
         Rejection{core::RejectReason::kUndecodable,
                   "a sample from writer " + sample.writer + " could not be decoded" +
                       (sample.what.empty() ? "" : " (" + sample.what + ")")});
}

void IngestPipeline::OnIdentityMismatch(const core::IdentityMismatch& sample) {
  Refuse(sample.map_id, sample.robot_id, sample.kind, sample.sample_id,
         Rejection{core::RejectReason::kRobotIdentityMismatch,
                   "writer " + sample.writer + " is authenticated as '" + sample.identity +
                       "', not as robot '" + sample.robot_id + "'"});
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
  SendAcks(acks);
}

void IngestPipeline::Tick() {
  std::vector<core::Ack> acks;
  std::vector<core::Reject> expired;
  const int64_t now = clock_();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const bool heartbeat = now - last_heartbeat_ns_ >= options_.ack_heartbeat_ns;
    if (heartbeat) last_heartbeat_ns_ = now;
    // Expiry and pruning run with the heartbeat (once a second): both walk what they hold.
    for (HeldSample& held :
         heartbeat ? held_.TakeHeldBefore(now - WaitNs(),
                                          [&](const std::string& map_id, const std::string& robot_id) {
                                            auto it = robots_.find({map_id, robot_id});
                                            return it == robots_.end() ||
                                                   now - it->second.last_keyframe_ns >= WaitNs();
                                          }) : std::vector<HeldSample>{}) {
      const std::string map_id = held.map_id, robot_id = SenderOf(held);
      const uint64_t keyframe_id = held.keyframe_id;
      expired.push_back({map_id, robot_id, KindOf(held.payload), SampleIdOf(held),
                         core::RejectReason::kUnknownKeyframe,
                         "keyframe " + std::to_string(keyframe_id) + " did not arrive within " +
                             std::to_string(options_.max_keyframe_wait.count()) + " ms"});
    }
    expired.insert(expired.end(), std::make_move_iterator(released_.begin()),
                   std::make_move_iterator(released_.end()));
    released_.clear();
    for (auto it = recent_detections_.begin(); heartbeat && it != recent_detections_.end();) {
      it = now - it->second.accepted_ns > options_.recent_detections_ns ? recent_detections_.erase(it)
                                                                          : std::next(it);
    }
    for (auto& [key, state] : robots_) {
      const bool active = now - state.last_sample_ns < options_.active_robot_ns;
      // Heartbeats repair acks lost on a VOLATILE topic (a robot that matched late).
      if (state.ack_due || (heartbeat && active && state.last_committed > 0)) {
        acks.push_back(AckLocked(key, state, now));
      }
    }
  }
  RefuseAll(expired);
  SendAcks(acks);
}

Status IngestPipeline::CreateMap(const std::string& map_id, const core::MapCategories& categories) {
  if (auto r = ValidateIds(map_id, "robot", options_.validation)) return InvalidArgument(r->message);
  if (Status s = mapping::CheckMapCategories(categories); !s.ok()) return s;
  std::lock_guard<std::mutex> lock(mutex_);
  if (maps_.count(map_id)) return Status(ErrorCode::kAlreadyExists, "map '" + map_id + "' exists");
  Status s = store_->CreateMap(map_id, categories);
  if (s.ok()) category_counts_[map_id] = mapping::CategoryNamesOf(categories).size();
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
  reply.undecodable_total = snapshot.undecodable_total;
  reply.undecodable = std::move(snapshot.undecodable);
  std::lock_guard<std::mutex> lock(mutex_);
  reply.pending_samples = held_.size();
  reply.pending_bytes = held_.bytes();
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
