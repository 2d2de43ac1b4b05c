// MappingWorker's restart half: the map rebuilt from the mapping log and stored, places renumbered
// as before, every change announced (mapping_worker.cc holds the live half).
#include "service/ingest/mapping_worker.h"

#include <cassert>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "service/core/log.h"
#include "service/ingest/map_event.h"

namespace placegraph::ingest {

Status MappingWorker::Rebuild() {
  using Entry = storage::MappingLogEntry;
  // The log first, exactly, a page at a time: the segmenter takes what it took before, flushing
  // where it flushed, so it makes the places (and ids) clients were told of. A logged input the
  // store lacks is skipped.
  size_t replayed = 0;
  bool ends_in_flush = true;  // an empty log awaits no flush
  for (uint64_t after = 0;;) {
    Result<storage::MappingLogPage> page = store_->LoadMappingLog(map_id_, after, rebuild_.page_rows);
    if (!page.ok()) return page.status();
    if (page->entries.empty()) break;
    for (const Entry& e : page->entries) {
      if (Status s = Take(e, /*skip_missing=*/true); !s.ok()) return s;
    }
    replayed += page->entries.size();
    ends_in_flush = page->entries.back().kind == Entry::Kind::kFlush;
    after = page->last_entry;
  }
  // Then what the log lacks (stored before the log existed, or not yet mapped when the daemon
  // stopped), as the store lists it: in a robot's order (each keyframe, its scans, its detections;
  // then scans of keyframes never stored; then loop closures), logged now.
  std::vector<Entry> appended;
  for (storage::UnloggedCursor at;;) {
    Result<storage::UnloggedInputsPage> page = store_->ListUnloggedInputs(map_id_, at, rebuild_.page_rows);
    if (!page.ok()) return page.status();
    if (page->entries.empty()) break;
    for (const Entry& e : page->entries) {
      if (Status s = Take(e, /*skip_missing=*/false); !s.ok()) return s;  // listed a moment ago
    }
    appended.insert(appended.end(), page->entries.begin(), page->entries.end());
    at = page->next;
  }
  // A flush is logged like any input, so one is made only when something awaits it.
  if (!appended.empty() || !ends_in_flush) {
    segmenter_->Flush();
    if (junctions_) junctions_->Flush();
    appended.push_back({Entry::Kind::kFlush, {}, {}});
  }

  return StoreRebuiltLayer(std::move(appended), replayed);
}

Status MappingWorker::ForEachStoredKeyframePlace(const std::function<void(const storage::KeyframePlace&)>& visit) {
  for (int64_t after = 0;;) {
    Result<std::vector<storage::KeyframePlace>> page = store_->ListKeyframePlaces(map_id_, after, rebuild_.page_rows);
    if (!page.ok()) return page.status();
    if (page->empty()) return Status::Ok();
    for (const storage::KeyframePlace& k : *page) visit(k);
    after = page->back().row;
  }
}

Status MappingWorker::StoreRebuiltLayer(std::vector<storage::MappingLogEntry> appended, size_t replayed) {
  // The rebuilt places take the stored ids of the keyframes they hold, so the ids clients know go
  // on naming the same places when the segmenter (a new release) numbers them otherwise.
  size_t keyframes = 0;
  // Keyframes whose stored place is not the segmenter's: while ids pass through unchanged (the
  // usual restart), the only rows to rewrite, so the file is read once.
  std::vector<std::pair<core::KeyframeRef, uint64_t>> differing;  // (keyframe, stored place)
  bool reread = false;
  Status counted = ForEachStoredKeyframePlace([&](const storage::KeyframePlace& k) {
    const uint64_t place = segmenter_->PlaceOf(k.keyframe).value_or(0);
    ids_.CountShared(k.place_id, place);
    if (place != k.place_id && !reread) {
      differing.emplace_back(k.keyframe, k.place_id);
      if (differing.size() > rebuild_.max_rewrites_kept) {
        reread = true;  // many rows to rewrite (a map stored before the log): read the file again
        std::vector<std::pair<core::KeyframeRef, uint64_t>>().swap(differing);
      }
    }
    ++keyframes;
  });
  if (!counted.ok()) return counted;
  Result<std::vector<storage::StoredPlace>> stored = store_->ListStoredPlaces(map_id_);  // merged ones too
  if (!stored.ok()) return stored.status();
  std::set<uint64_t> stored_ids, stored_live, live;
  for (const storage::StoredPlace& p : *stored) {
    stored_ids.insert(p.id);
    if (p.merged_into == 0) stored_live.insert(p.id);
  }
  for (const auto& [id, place] : segmenter_->places()) {
    if (place.merged_into == 0) live.insert(id);
  }
  Result<std::vector<core::PlaceEdge>> stored_edges = store_->ListPlaceEdges(map_id_);
  if (!stored_edges.ok()) return stored_edges.status();
  ids_.Match(live, stored_ids, *stored_edges);
  std::set<uint64_t> stored_edge_ids;
  for (const core::PlaceEdge& e : *stored_edges) stored_edge_ids.insert(e.id);
  std::map<uint64_t, uint64_t> retired;  // stored id -> public place it went into (0: none, dropped)
  for (const PlaceIdTranslation::Retired& r : ids_.RetiredAmong(stored_live)) retired[r.stored_id] = r.into;

  // The rebuilt layer replaces the file's places and edges: the live places as rebuilt, the
  // merged ones clients were told of as stored, and each retired place merged into its successor.
  // Of the keyframe rows, only those naming another place are written (after a replay, usually none).
  storage::PlaceGraphUpdate update;
  update.map_id = map_id_;
  update.replaces_layer = true;
  const size_t logged_now = appended.size();
  update.log = std::move(appended);
  for (uint64_t id : live) update.places.push_back(Categorized(ids_.Public(segmenter_->places().at(id))));
  for (storage::StoredPlace& place : *stored) {
    auto it = retired.find(place.id);
    if (place.merged_into == 0 && (it == retired.end() || it->second == 0)) continue;
    if (it != retired.end()) place.merged_into = it->second;
    update.places.push_back(std::move(place));
  }
  for (const auto& [id, edge] : segmenter_->edges()) update.edges.push_back(ids_.Public(edge));
  const auto correct = [&](const core::KeyframeRef& keyframe, uint64_t stored_place) {
    const uint64_t place = ids_.Place(segmenter_->PlaceOf(keyframe).value_or(0));
    if (place != stored_place) update.keyframe_places.emplace_back(keyframe, place);
  };
  if (ids_.identity() && !reread) {
    for (const auto& [keyframe, stored_place] : differing) correct(keyframe, stored_place);
  } else {
    Status compared = ForEachStoredKeyframePlace([&](const storage::KeyframePlace& k) { correct(k.keyframe, k.place_id); });
    if (!compared.ok()) return compared;
  }
  const size_t corrected = update.keyframe_places.size();
  JunctionMapper::Step junction_step;
  if (junctions_) {
    Result<storage::StoredJunctionLayer> stored_junctions = store_->ListJunctionLayer(map_id_);
    if (!stored_junctions.ok()) return stored_junctions.status();
    junction_step = junctions_->Rebuilt([this](const core::KeyframeRef& k) { return PublicPlaceOf(k); }, *stored_junctions);
    update.junctions = std::move(junction_step.update);
  }
  if (Status s = store_->EnqueuePlaceGraphUpdate(std::move(update)); !s.ok()) return s;
  if (Status s = store_->Flush(); !s.ok()) return s;
  if (junctions_) {
    PG_LOG(kInfo) << "map " << map_id_ << ": rebuilt " << junctions_->layer().junctions().size() << " junctions and "
                  << junctions_->layer().edges().size() << " corridor edges";
    for (core::MapEvent& e : junction_step.events) on_event_(std::move(e));
  }
  PG_LOG(kInfo) << "map " << map_id_ << ": rebuilt " << live.size() << " live places from " << keyframes
                << " keyframes (" << replayed << " logged inputs replayed, " << logged_now << " logged now, "
                << corrected << " keyframe places rewritten"
                << (ids_.identity() ? ")" : ", stored place ids kept for places segmented otherwise)");
  if (!ids_.identity()) AnnounceRenumbering(retired, live, stored_ids, stored_edge_ids);
  return Status::Ok();
}

void MappingWorker::AnnounceRenumbering(const std::map<uint64_t, uint64_t>& retired, const std::set<uint64_t>& live,
                                        const std::set<uint64_t>& stored_ids, const std::set<uint64_t>& stored_edge_ids) {
  for (const auto& [id, into] : retired) {
    if (into == 0) continue;
    on_event_(EventFor(map_id_, core::EntityKind::kPlace, id, core::EventKind::kMerged, into,
                       "place " + std::to_string(id) + ", merged into place " + std::to_string(into) + " (rebuild)"));
  }
  for (uint64_t id : ids_.UnclaimedEdges()) {
    on_event_(EventFor(map_id_, core::EntityKind::kEdge, id, core::EventKind::kRemoved, 0,
                       "edge " + std::to_string(id) + " (rebuild)"));
  }
  for (const auto& [segmenter_id, edge] : segmenter_->edges()) {
    const uint64_t id = ids_.KnownEdge(segmenter_id).value_or(0);  // every one was stored just now
    const core::EventKind kind = stored_edge_ids.count(id) ? core::EventKind::kUpdated : core::EventKind::kCreated;
    on_event_(EventFor(map_id_, core::EntityKind::kEdge, id, kind, 0, "edge " + std::to_string(id) + " (rebuild)"));
  }
  for (uint64_t id : live) {
    const uint64_t public_id = ids_.Place(id);
    const core::EventKind kind = stored_ids.count(public_id) ? core::EventKind::kUpdated : core::EventKind::kCreated;
    on_event_(EventFor(map_id_, core::EntityKind::kPlace, public_id, kind, 0,
                       "place " + std::to_string(public_id) + " (rebuild)"));
  }
}

}  // namespace placegraph::ingest
