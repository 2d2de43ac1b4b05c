#include "service/ingest/mapping_worker.h"

#include <map>
#include <set>
#include <utility>

#include "service/core/log.h"

namespace placegraph::ingest {
namespace {

constexpr size_t kMaxSamplesPerStep = 256;  // bounds the latency of one commit + events

core::MapEvent EventFor(const std::string& map_id, core::EntityKind entity, uint64_t id,
                        core::EventKind kind, uint64_t merged_into, std::string detail) {
  core::MapEvent e;
  e.map_id = map_id;
  e.entity = entity;
  e.entity_id = id;
  e.kind = kind;
  e.merged_into_id = merged_into;
  e.detail = std::move(detail);
  return e;
}

}  // namespace

MappingWorker::MappingWorker(std::string map_id,
                             std::unique_ptr<mapping::PlaceSegmenterInterface> segmenter,
                             storage::MapStoreInterface* store, EventSink on_event)
    : map_id_(std::move(map_id)),
      segmenter_(std::move(segmenter)),
      store_(store),
      on_event_(std::move(on_event)) {}

MappingWorker::~MappingWorker() { Stop(); }

Status MappingWorker::Rebuild() {
  using Entry = storage::MappingLogEntry;
  auto keyframes = store_->LoadKeyframes(map_id_, segmenter_->reads_descriptors());
  if (!keyframes.ok()) return keyframes.status();
  auto detections = store_->LoadDetections(map_id_);
  if (!detections.ok()) return detections.status();
  auto closures = store_->LoadLoopClosures(map_id_);
  if (!closures.ok()) return closures.status();
  // Only the keys of the map's keyframe scans: each scan is loaded when the segmenter takes it,
  // so a large map's ranges never sit in memory together.
  auto scan_keys = store_->ListScanKeys(map_id_);
  if (!scan_keys.ok()) return scan_keys.status();
  auto log = store_->LoadMappingLog(map_id_);
  if (!log.ok()) return log.status();
  std::map<core::KeyframeRef, const core::Keyframe*> keyframe_of;
  for (const auto& k : *keyframes) keyframe_of[{k.robot_id, k.keyframe_id}] = &k;
  std::map<core::KeyframeRef, const core::DetectionSet*> detections_of;
  for (const auto& d : *detections) detections_of[{d.robot_id, d.keyframe_id}] = &d;
  std::map<std::pair<core::KeyframeRef, core::KeyframeRef>, const core::LoopClosure*> closure_of;
  for (const auto& c : *closures) {
    closure_of[{{c.robot_id, c.keyframe_id}, {c.matched_robot_id, c.matched_keyframe_id}}] = &c;
  }
  using ScanRow = std::pair<std::string, uint64_t>;  // (robot, scan id): a scan's row

  // The log first, exactly: the segmenter takes what it took before, flushing where it flushed,
  // so it makes the places (and ids) clients were told of.
  std::set<core::KeyframeRef> logged_keyframes, logged_detections;
  std::set<std::pair<core::KeyframeRef, core::KeyframeRef>> logged_closures;
  std::set<ScanRow> logged_scans;
  for (const Entry& e : *log) {
    switch (e.kind) {
      case Entry::Kind::kKeyframe:
        if (auto it = keyframe_of.find(e.keyframe); it != keyframe_of.end()) segmenter_->AddKeyframe(*it->second);
        logged_keyframes.insert(e.keyframe);
        break;
      case Entry::Kind::kDetections:
        if (auto it = detections_of.find(e.keyframe); it != detections_of.end()) segmenter_->AddDetections(*it->second);
        logged_detections.insert(e.keyframe);
        break;
      case Entry::Kind::kLoopClosure:
        if (auto it = closure_of.find({e.keyframe, e.matched}); it != closure_of.end()) {
          segmenter_->AddLoopClosure(*it->second);
        }
        logged_closures.insert({e.keyframe, e.matched});
        break;
      case Entry::Kind::kScan: {
        // A logged scan the store lacks is skipped, like a logged keyframe it lacks.
        Result<core::Scan> scan = store_->LoadScan(map_id_, e.keyframe.robot_id, e.scan_id);
        if (scan.ok()) {
          segmenter_->AddScan(*scan);
        } else if (scan.status().code() != ErrorCode::kNotFound) {
          return scan.status();
        }
        logged_scans.insert({e.keyframe.robot_id, e.scan_id});
        break;
      }
      case Entry::Kind::kFlush: segmenter_->Flush(); break;
    }
  }
  // Then what the log lacks (stored before the log existed, or not yet mapped when the daemon
  // stopped), in arrival order, logged now: each keyframe, its scans, its detections (the order a
  // robot sends them), then scans of keyframes never stored, then loop closures.
  std::vector<Entry> appended;
  std::map<core::KeyframeRef, std::vector<const storage::ScanKey*>> unlogged_scans_at;  // arrival order each
  for (const storage::ScanKey& s : *scan_keys) {
    if (!logged_scans.count({s.robot_id, s.scan_id})) unlogged_scans_at[{s.robot_id, s.keyframe_id}].push_back(&s);
  }
  const auto add_scan = [&](const storage::ScanKey& key) -> Status {
    Result<core::Scan> scan = store_->LoadScan(map_id_, key.robot_id, key.scan_id);
    if (!scan.ok()) return scan.status();  // listed a moment ago: the store is failing
    segmenter_->AddScan(*scan);
    appended.push_back({Entry::Kind::kScan, {key.robot_id, key.keyframe_id}, {}, key.scan_id});
    return Status::Ok();
  };
  const auto add_scans_at = [&](const core::KeyframeRef& ref) -> Status {
    auto it = unlogged_scans_at.find(ref);
    if (it == unlogged_scans_at.end()) return Status::Ok();
    for (const storage::ScanKey* s : it->second) {
      if (Status added = add_scan(*s); !added.ok()) return added;
    }
    unlogged_scans_at.erase(it);
    return Status::Ok();
  };
  for (const core::Keyframe& k : *keyframes) {
    const core::KeyframeRef ref{k.robot_id, k.keyframe_id};
    if (!logged_keyframes.count(ref)) {
      segmenter_->AddKeyframe(k);
      appended.push_back({Entry::Kind::kKeyframe, ref, {}});
    }
    if (Status s = add_scans_at(ref); !s.ok()) return s;
    if (auto it = detections_of.find(ref); it != detections_of.end() && !logged_detections.count(ref)) {
      segmenter_->AddDetections(*it->second);
      appended.push_back({Entry::Kind::kDetections, ref, {}});
    }
  }
  for (const storage::ScanKey& s : *scan_keys) {  // what is left: scans of keyframes never stored
    if (!unlogged_scans_at.count({s.robot_id, s.keyframe_id}) || logged_scans.count({s.robot_id, s.scan_id})) continue;
    if (Status added = add_scan(s); !added.ok()) return added;
  }
  for (const core::LoopClosure& c : *closures) {  // arrival order
    const core::KeyframeRef current{c.robot_id, c.keyframe_id}, matched{c.matched_robot_id, c.matched_keyframe_id};
    if (logged_closures.count({current, matched})) continue;
    segmenter_->AddLoopClosure(c);
    appended.push_back({Entry::Kind::kLoopClosure, current, matched});
  }
  // A flush is logged like any input, so one is made only when something awaits it.
  if (!appended.empty() || (!log->empty() && log->back().kind != Entry::Kind::kFlush)) {
    segmenter_->Flush();
    appended.push_back({Entry::Kind::kFlush, {}, {}});
  }

  // The rebuilt layer replaces what the file held: every place, edge and keyframe place.
  storage::PlaceGraphUpdate update;
  update.map_id = map_id_;
  update.replaces_layer = true;
  update.log = appended;
  for (const auto& [id, place] : segmenter_->places()) update.places.push_back(Categorized(place));
  for (const auto& [id, edge] : segmenter_->edges()) update.edges.push_back(edge);
  for (const core::Keyframe& k : *keyframes) {
    if (auto place = segmenter_->PlaceOf({k.robot_id, k.keyframe_id})) {
      update.keyframe_places.emplace_back(core::KeyframeRef{k.robot_id, k.keyframe_id}, *place);
    }
  }
  if (Status s = store_->EnqueuePlaceGraphUpdate(std::move(update)); !s.ok()) return s;
  if (Status s = store_->Flush(); !s.ok()) return s;
  PG_LOG(kInfo) << "map " << map_id_ << ": rebuilt " << segmenter_->places().size() << " places from "
                << keyframes->size() << " keyframes (" << log->size() << " logged inputs replayed, "
                << appended.size() << " logged now)";
  return Status::Ok();
}

storage::StoredPlace MappingWorker::Categorized(const core::Place& place) const {
  storage::StoredPlace stored = storage::StoredPlace::Of(place);
  if (stored.category.empty()) stored.category = categories_.Guess(place);
  return stored;
}

void MappingWorker::Start() {
  thread_ = std::thread([this] { Run(); });
}

void MappingWorker::Submit(MappingSample sample) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(sample));
    ++submitted_;
  }
  wakeup_.notify_one();
}

void MappingWorker::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!thread_.joinable()) return;
    stopping_ = true;
  }
  wakeup_.notify_one();
  thread_.join();
}

void MappingWorker::WaitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  const uint64_t target = submitted_;
  idle_.wait(lock, [&] { return processed_ >= target || !thread_.joinable(); });
}

void MappingWorker::Run() {
  while (true) {
    std::vector<MappingSample> batch;
    bool stopping = false;
    bool idle = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wakeup_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      while (!queue_.empty() && batch.size() < kMaxSamplesPerStep) {
        batch.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      stopping = stopping_ && queue_.empty();
      idle = queue_.empty();
    }
    std::vector<core::KeyframeRef> added;
    for (const auto& s : batch) {
      if (auto* k = std::get_if<core::Keyframe>(&s)) added.push_back({k->robot_id, k->keyframe_id});
    }
    std::vector<storage::MappingLogEntry> log = LogOf(batch);
    std::vector<core::PlaceChange> changes = Apply(batch);
    unflushed_ = unflushed_ || !batch.empty();
    // Deferred culling runs whenever the queue runs dry, so a quiet map is fully culled.
    if ((idle || stopping) && unflushed_) {
      unflushed_ = false;
      auto flushed = segmenter_->Flush();
      changes.insert(changes.end(), flushed.begin(), flushed.end());
      log.push_back({storage::MappingLogEntry::Kind::kFlush, {}, {}});
    }
    if (!log.empty()) Persist(changes, added, std::move(log));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      processed_ += batch.size();
    }
    idle_.notify_all();
    if (stopping) return;
  }
}

std::vector<core::PlaceChange> MappingWorker::Apply(std::vector<MappingSample>& samples) {
  std::vector<core::PlaceChange> changes;
  for (MappingSample& sample : samples) {
    std::vector<core::PlaceChange> c = std::visit(
        [this](auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, core::Keyframe>) return segmenter_->AddKeyframe(s);
          else if constexpr (std::is_same_v<T, core::DetectionSet>) return segmenter_->AddDetections(s);
          else if constexpr (std::is_same_v<T, core::Scan>) return segmenter_->AddScan(s);
          else return segmenter_->AddLoopClosure(s);
        },
        sample);
    changes.insert(changes.end(), c.begin(), c.end());
  }
  return changes;
}

std::vector<storage::MappingLogEntry> MappingWorker::LogOf(const std::vector<MappingSample>& samples) {
  using Entry = storage::MappingLogEntry;
  std::vector<Entry> log;
  for (const MappingSample& sample : samples) {
    if (auto* k = std::get_if<core::Keyframe>(&sample)) {
      log.push_back({Entry::Kind::kKeyframe, {k->robot_id, k->keyframe_id}, {}});
    } else if (auto* d = std::get_if<core::DetectionSet>(&sample)) {
      log.push_back({Entry::Kind::kDetections, {d->robot_id, d->keyframe_id}, {}});
    } else if (auto* c = std::get_if<core::LoopClosure>(&sample)) {
      log.push_back({Entry::Kind::kLoopClosure, {c->robot_id, c->keyframe_id}, {c->matched_robot_id, c->matched_keyframe_id}});
    } else if (auto* s = std::get_if<core::Scan>(&sample)) {
      log.push_back({Entry::Kind::kScan, {s->robot_id, s->keyframe_id}, {}, s->scan_id});
    }
  }
  return log;
}

void MappingWorker::Persist(const std::vector<core::PlaceChange>& changes,
                            const std::vector<core::KeyframeRef>& added, std::vector<storage::MappingLogEntry> log) {
  using Kind = core::PlaceChange::Kind;
  std::map<uint64_t, core::EventKind> places, edges;  // one event per entity and step
  std::set<core::KeyframeRef> moved(added.begin(), added.end());
  std::map<uint64_t, uint64_t> merged_into;
  for (const core::PlaceChange& c : changes) {
    switch (c.kind) {
      case Kind::kPlaceCreated: places[c.id] = core::EventKind::kCreated; break;
      case Kind::kPlaceUpdated: places.try_emplace(c.id, core::EventKind::kUpdated); break;
      case Kind::kPlaceMerged:
        places[c.id] = core::EventKind::kMerged;
        places.try_emplace(c.merged_into, core::EventKind::kUpdated);
        merged_into[c.id] = c.merged_into;
        break;
      case Kind::kEdgeCreated: edges[c.id] = core::EventKind::kCreated; break;
      case Kind::kEdgeUpdated: edges.try_emplace(c.id, core::EventKind::kUpdated); break;
      case Kind::kEdgeRemoved: edges[c.id] = core::EventKind::kRemoved; break;
      case Kind::kKeyframeAssigned: moved.insert(c.keyframe); break;
    }
  }
  storage::PlaceGraphUpdate update;
  update.map_id = map_id_;
  update.log = std::move(log);
  for (const auto& [id, kind] : places) {
    auto it = segmenter_->places().find(id);
    if (it == segmenter_->places().end()) continue;
    update.places.push_back(Categorized(it->second));
    // A merged place's keyframes now belong to the survivor.
    if (kind == core::EventKind::kMerged) moved.insert(it->second.keyframes.begin(), it->second.keyframes.end());
  }
  for (const auto& [id, kind] : edges) {
    if (kind == core::EventKind::kRemoved) {
      update.removed_edges.push_back(id);
    } else if (auto it = segmenter_->edges().find(id); it != segmenter_->edges().end()) {
      update.edges.push_back(it->second);
    }
  }
  for (const core::KeyframeRef& k : moved) {
    if (auto place = segmenter_->PlaceOf(k)) update.keyframe_places.emplace_back(k, *place);
  }
  if (Status s = store_->EnqueuePlaceGraphUpdate(std::move(update)); !s.ok()) {
    PG_LOG(kError) << "map " << map_id_ << ": place layer not stored: " << s.ToString();
    return;
  }
  if (Status s = store_->Flush(); !s.ok()) {
    PG_LOG(kError) << "map " << map_id_ << ": place layer commit failed: " << s.ToString();
    return;
  }
  // Events only once committed, so a subscriber never hears of a place the file lacks.
  for (const auto& [id, kind] : places) {
    const uint64_t into = kind == core::EventKind::kMerged ? merged_into[id] : 0;
    std::string detail = "place " + std::to_string(id);
    if (auto it = segmenter_->places().find(id); it != segmenter_->places().end()) {
      detail += ": " + std::to_string(it->second.keyframes.size()) + " keyframes";
    }
    if (into) detail += ", merged into place " + std::to_string(into);
    core::MapEvent e = EventFor(map_id_, core::EntityKind::kPlace, id, kind, into, std::move(detail));
    on_event_(std::move(e));
  }
  for (const auto& [id, kind] : edges) {
    core::MapEvent e = EventFor(map_id_, core::EntityKind::kEdge, id, kind, 0, "edge " + std::to_string(id));
    on_event_(std::move(e));
  }
}

}  // namespace placegraph::ingest
