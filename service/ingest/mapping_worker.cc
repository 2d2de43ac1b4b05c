#include "service/ingest/mapping_worker.h"

#include <cassert>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "service/core/log.h"
#include "service/ingest/map_event.h"
#include "service/mapping/corridor_place_admission.h"

namespace placegraph::ingest {
namespace {

constexpr size_t kMaxSamplesPerStep = 256;  // bounds the latency of one commit + events

// Hands a loaded input to `take`; one the store lacks is skipped when `skip_missing`, else an error.
template <typename T, typename Take>
Status TakeLoaded(Result<T> loaded, bool skip_missing, Take take) {
  if (loaded.ok()) {
    take(*loaded);
    return Status::Ok();
  }
  if (skip_missing && loaded.status().code() == ErrorCode::kNotFound) return Status::Ok();
  return loaded.status();
}

}  // namespace

Status ArrivalOrderOptions::Validate() const {
  if (Status s = sequencer.Validate(); !s.ok()) return s;
  if (quiet.count() <= 0) return InvalidArgument("quiet must be > 0 ms");
  return Status::Ok();
}

Status RebuildOptions::Validate() const {
  if (page_rows < 1) return InvalidArgument("RebuildOptions.page_rows must be >= 1");
  return Status::Ok();
}

MappingWorker::MappingWorker(std::string map_id,
                             std::unique_ptr<mapping::PlaceSegmenterInterface> segmenter,
                             storage::MapStoreInterface* store, EventSink on_event, RebuildOptions rebuild,
                             std::unique_ptr<mapping::junction_layer::JunctionLayer> junctions,
                             ArrivalOrderOptions order,
                             const mapping::edge_objects::TrackAssociationInterface* association,
                             const core::MapCategories& categories)
    : map_id_(std::move(map_id)),
      segmenter_(std::move(segmenter)),
      category_layer_(mapping::CategoryNamesOf(categories), mapping::CategoryFilterOptions{.category_prior = categories.prior}),
      junctions_(junctions ? std::make_unique<JunctionMapper>(map_id_, std::move(junctions),
                                                              mapping::edge_objects::EdgeObjectOptions{}, association)
                           : nullptr),
      order_(order),
      sequencer_(order.sequencer),
      store_(store),
      on_event_(std::move(on_event)),
      rebuild_(rebuild) {
  assert(order.Validate().ok());
  assert(rebuild_.Validate().ok());
  // A junction lies in a corridor (DESIGN.md): the rule placegraph-eval's in-process mapping uses too.
  if (junctions_) {
    // The guess from objects and shape, as before robots sent classifier vectors: a map's own
    // category list need not name corridors.
    junctions_->SetAdmission(mapping::CorridorPlaceAdmission(
        *segmenter_, [this](const core::Place& place) { return categories_.Guess(place); }));
  }
}

MappingWorker::~MappingWorker() { Stop(); }

Status MappingWorker::Take(const storage::MappingLogEntry& e, bool skip_missing) {
  using Kind = storage::MappingLogEntry::Kind;
  switch (e.kind) {
    case Kind::kKeyframe:
      return TakeLoaded(store_->LoadKeyframe(map_id_, e.keyframe, segmenter_->reads_descriptors()), skip_missing,
                        [this](const core::Keyframe& k) {
                          segmenter_->AddKeyframe(k);
                          if (junctions_) junctions_->AddKeyframe(k);
                        });
    case Kind::kDetections:
      return TakeLoaded(store_->LoadDetections(map_id_, e.keyframe), skip_missing,
                        [this](const core::DetectionSet& d) {
                          segmenter_->AddDetections(d);
                          if (junctions_) junctions_->AddDetections(d);
                        });
    case Kind::kLoopClosure:
      return TakeLoaded(store_->LoadLoopClosure(map_id_, e.keyframe, e.matched), skip_missing,
                        [this](const core::LoopClosure& c) { segmenter_->AddLoopClosure(c); });
    case Kind::kScan:
      return TakeLoaded(store_->LoadScan(map_id_, e.keyframe.robot_id, e.scan_id), skip_missing,
                        [this](const core::Scan& s) {
                          segmenter_->AddScan(s);
                          if (junctions_) junctions_->AddScan(s);
                        });
    case Kind::kCategoryVector:
      return TakeLoaded(store_->LoadCategoryVector(map_id_, e.keyframe), skip_missing,
                        [this](const core::CategoryVector& v) { TakeCategoryVector(v); });
    case Kind::kFlush:
      segmenter_->Flush();
      if (junctions_) junctions_->Flush();
      return Status::Ok();
  }
  return Status::Ok();
}

uint64_t MappingWorker::PublicPlaceOf(const core::KeyframeRef& keyframe) {
  const std::optional<uint64_t> place = segmenter_->PlaceOf(keyframe);
  return place ? ids_.Place(*place) : 0;
}

storage::StoredPlace MappingWorker::Categorized(const core::Place& place) {
  storage::StoredPlace stored = storage::StoredPlace::Of(place);
  if (auto label = category_layer_.LabelOf(place.id, place.keyframes)) {
    stored.category = label->category;
    stored.category_vectors = label->vectors;
    stored.category_probability = static_cast<float>(label->probability);
  } else if (stored.category.empty()) {
    stored.category = categories_.Guess(place);
  }
  return stored;
}

std::vector<core::PlaceChange> MappingWorker::TakeCategoryVector(const core::CategoryVector& vector) {
  // Ingest checked the length against the map's list; a log replayed under another list is not.
  if (vector.probabilities.size() != category_layer_.names().size()) return {};
  const core::KeyframeRef keyframe{vector.robot_id, vector.keyframe_id};
  if (!category_layer_.Add(keyframe, vector.stamp_ns, vector.probabilities)) return {};
  const std::optional<uint64_t> place = segmenter_->PlaceOf(keyframe);
  if (!place) return {};
  return {core::PlaceChange{core::PlaceChange::Kind::kPlaceUpdated, *place, 0, {}}};
}

void MappingWorker::DropRepeatedVectors(std::vector<MappingSample>& samples) const {
  std::set<core::KeyframeRef> seen;
  std::erase_if(samples, [&](const MappingSample& s) {
    const auto* v = std::get_if<core::CategoryVector>(&s);
    if (v == nullptr) return false;
    const core::KeyframeRef keyframe{v->robot_id, v->keyframe_id};
    return category_layer_.Has(keyframe) || !seen.insert(keyframe).second;
  });
}

void MappingWorker::Start() {
  thread_ = std::thread([this] { Run(); });
}

void MappingWorker::Submit(MappingSample sample) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back({std::move(sample), mapping::SampleSequencer::Clock::now()});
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

uint64_t MappingWorker::QueueDepth() {
  std::lock_guard<std::mutex> lock(mutex_);
  return submitted_ - processed_;
}

void MappingWorker::WaitIdle() {
  std::unique_lock<std::mutex> lock(mutex_);
  const uint64_t target = submitted_;
  idle_.wait(lock, [&] { return settled_ >= target || !thread_.joinable(); });
}

void MappingWorker::Run() {
  while (true) {
    std::vector<Arrival> batch;
    bool stopping = false;
    bool quiet = false;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      const auto woken = [&] { return stopping_ || !queue_.empty(); };
      if (!sequencer_.empty() || unflushed_) {
        quiet = !wakeup_.wait_for(lock, order_.quiet, woken);  // something awaits the quiet point
      } else {
        wakeup_.wait(lock, woken);
      }
      while (!queue_.empty() && batch.size() < kMaxSamplesPerStep) {
        batch.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      stopping = stopping_ && queue_.empty();
    }
    const bool settle = quiet || stopping;
    // The segmenter takes the samples in the run's order, not the order they came in.
    std::vector<MappingSample> ordered;
    const auto take = [&ordered](std::vector<mapping::SampleSequencer::Sample> released) {
      for (auto& r : released) {
        ordered.push_back(std::visit([](auto&& x) -> MappingSample { return std::move(x); }, std::move(r)));
      }
    };
    for (Arrival& a : batch) {
      take(sequencer_.Add(std::visit([](auto&& x) -> mapping::SampleSequencer::Sample { return std::move(x); },
                                     std::move(a.sample)),
                          a.at));
    }
    if (settle) take(sequencer_.Drain());
    std::vector<core::KeyframeRef> added;
    for (const auto& s : ordered) {
      if (auto* k = std::get_if<core::Keyframe>(&s)) added.push_back({k->robot_id, k->keyframe_id});
    }
    DropRepeatedVectors(ordered);
    std::vector<storage::MappingLogEntry> log = LogOf(ordered);
    std::vector<core::PlaceChange> changes = Apply(ordered);
    unflushed_ = unflushed_ || !ordered.empty();
    // Deferred culling runs at the quiet point, so a quiet map is fully culled.
    if (settle && unflushed_) {
      unflushed_ = false;
      auto flushed = segmenter_->Flush();
      if (junctions_) junctions_->Flush();
      changes.insert(changes.end(), flushed.begin(), flushed.end());
      log.push_back({storage::MappingLogEntry::Kind::kFlush, {}, {}});
    }
    if (!log.empty()) Persist(changes, added, std::move(log));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      processed_ += batch.size();
      if (settle || (sequencer_.empty() && !unflushed_)) settled_ = processed_;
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
          if constexpr (std::is_same_v<T, core::Keyframe>) {
            if (junctions_) junctions_->AddKeyframe(s);
            return segmenter_->AddKeyframe(s);
          } else if constexpr (std::is_same_v<T, core::DetectionSet>) {
            if (junctions_) junctions_->AddDetections(s);
            return segmenter_->AddDetections(s);
          } else if constexpr (std::is_same_v<T, core::Scan>) {
            if (junctions_) junctions_->AddScan(s);
            return segmenter_->AddScan(s);
          } else if constexpr (std::is_same_v<T, core::CategoryVector>) {
            return TakeCategoryVector(s);
          } else {
            return segmenter_->AddLoopClosure(s);
          }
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
    } else if (auto* v = std::get_if<core::CategoryVector>(&sample)) {
      log.push_back({Entry::Kind::kCategoryVector, {v->robot_id, v->keyframe_id}, {}});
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
    update.places.push_back(Categorized(ids_.Public(it->second)));
    // A merged place's keyframes now belong to the survivor.
    if (kind == core::EventKind::kMerged) moved.insert(it->second.keyframes.begin(), it->second.keyframes.end());
  }
  for (const auto& [id, kind] : edges) {
    if (kind == core::EventKind::kRemoved) {
      if (auto known = ids_.KnownEdge(id)) update.removed_edges.push_back(*known);  // else never stored
    } else if (auto it = segmenter_->edges().find(id); it != segmenter_->edges().end()) {
      update.edges.push_back(ids_.Public(it->second));
    }
  }
  for (const core::KeyframeRef& k : moved) {
    if (auto place = segmenter_->PlaceOf(k)) update.keyframe_places.emplace_back(k, ids_.Place(*place));
  }
  JunctionMapper::Step junction_step;
  if (junctions_) {
    junction_step = junctions_->TakeStep([this](const core::KeyframeRef& k) { return PublicPlaceOf(k); });
    update.junctions = std::move(junction_step.update);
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
  for (const auto& [segmenter_id, kind] : places) {
    const uint64_t id = ids_.Place(segmenter_id);
    const uint64_t into = kind == core::EventKind::kMerged ? ids_.Place(merged_into[segmenter_id]) : 0;
    std::string detail = "place " + std::to_string(id);
    if (auto it = segmenter_->places().find(segmenter_id); it != segmenter_->places().end()) {
      detail += ": " + std::to_string(it->second.keyframes.size()) + " keyframes";
    }
    if (into) detail += ", merged into place " + std::to_string(into);
    core::MapEvent e = EventFor(map_id_, core::EntityKind::kPlace, id, kind, into, std::move(detail));
    on_event_(std::move(e));
  }
  for (const auto& [segmenter_id, kind] : edges) {
    const std::optional<uint64_t> id = ids_.KnownEdge(segmenter_id);
    if (!id) continue;  // made and removed within the step: never stored
    core::MapEvent e = EventFor(map_id_, core::EntityKind::kEdge, *id, kind, 0, "edge " + std::to_string(*id));
    on_event_(std::move(e));
  }
  for (core::MapEvent& e : junction_step.events) on_event_(std::move(e));
}

}  // namespace placegraph::ingest
