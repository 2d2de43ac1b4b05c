// One thread per map: feeds the map's accepted samples to its place segmenter (and its scans to
// the junction layer) in the run's order, stores what changed, then publishes map events. The
// daemon owns one per map it serves.
#ifndef PLACEGRAPH_SERVICE_INGEST_MAPPING_WORKER_H_
#define PLACEGRAPH_SERVICE_INGEST_MAPPING_WORKER_H_

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <variant>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"
#include "service/core/service_messages.h"
#include "service/ingest/junction_mapper.h"
#include "service/ingest/place_id_translation.h"
#include "service/mapping/place_category_guesser.h"
#include "service/mapping/place_category_layer.h"
#include "service/mapping/place_segmenter_interface.h"
#include "service/mapping/sample_sequencer.h"
#include "storage/map_store_interface.h"

namespace placegraph::ingest {

using MappingSample = std::variant<core::Keyframe, core::DetectionSet, core::LoopClosure, core::Scan, core::CategoryVector>;

// How a restart reads the file back (Rebuild): bounded pages, bounded memory.
struct RebuildOptions {
  uint32_t page_rows = 1024;  // rows of the log, of what it lacks, of keyframe places read at a time
  // Keyframe rows whose stored place is wrong that the rebuild remembers from its first read;
  // past this (a map stored before its mapping log) it reads the keyframe places again instead.
  size_t max_rewrites_kept = 65536;

  // Names the broken rule: page_rows >= 1.
  Status Validate() const;
};

// How the worker makes a map independent of when DDS delivered its samples (README "The map of a
// run"): the order the segmenter takes them in, and the quiet point where the rest goes.
struct ArrivalOrderOptions {
  mapping::SampleSequencerOptions sequencer;  // each robot's keyframes with their detections and scans, robots by stamp
  // The map quiet this long (no sample queued): held samples go and deferred culling runs. The
  // defined point of a run's end (or pause), not whenever the queue happens to run dry.
  std::chrono::milliseconds quiet{250};

  // Names the broken rule: the sequencer's, quiet > 0.
  Status Validate() const;
};

class MappingWorker {
 public:
  using EventSink = std::function<void(core::MapEvent)>;

  // `store` outlives the worker; `on_event` runs on the worker thread after each commit (the
  // daemon numbers the events). `rebuild` and `order` must validate (asserted). `junctions` (may be
  // null: no junction layer) takes every scan the segmenter takes, in the same order, replay included.
  // `association` (null: the gated-bearing rule) pairs the edge objects' detections; it outlives the worker.
  // `categories` (mapping::CheckMapCategories holds) names the places from robots' classifier vectors.
  MappingWorker(std::string map_id, std::unique_ptr<mapping::PlaceSegmenterInterface> segmenter,
                storage::MapStoreInterface* store, EventSink on_event, RebuildOptions rebuild = {},
                std::unique_ptr<mapping::junction_layer::JunctionLayer> junctions = nullptr,
                ArrivalOrderOptions order = {},
                const mapping::edge_objects::TrackAssociationInterface* association = nullptr,
                const core::MapCategories& categories = {});
  ~MappingWorker();  // Stop()s

  // Replays the map's mapping log (the inputs the segmenter took, in its order, with its flushes)
  // so the places and their ids are the ones clients were told of, then what the log lacks in a
  // robot's order (logged now), and stores the resulting place layer; call once before Start.
  // Inputs are loaded from the store one at a time as the segmenter takes them, and the log, what
  // it lacks and the keyframes' stored places are read a page at a time, so a map is never held
  // whole: memory is the segmenter's. Errors: the store's.
  Status Rebuild();
  void Start();
  // Queues a sample already accepted by ingest (a copy: the store owns the original).
  void Submit(MappingSample sample);
  // Processes what is queued and held, flushes deferred culling, stores it, and joins the thread.
  // (The same happens whenever the map has been quiet for ArrivalOrderOptions::quiet.)
  void Stop();
  // Blocks until everything submitted before the call is processed, the quiet point that follows
  // it has passed, and all of it is committed (tests, the restart benchmark).
  void WaitIdle();
  // Samples submitted and not yet taken by the segmenter (status). Thread-safe.
  uint64_t QueueDepth();

 private:
  void Run();
  // Loads the input `entry` names from the store and hands it to the segmenter (a flush: flushes).
  // One the store lacks is skipped when `skip_missing`, else its kNotFound is returned.
  Status Take(const storage::MappingLogEntry& entry, bool skip_missing);
  // Stores the rebuilt place layer under the ids clients know (PlaceIdTranslation) with the inputs
  // logged now; when the segmenter numbered places otherwise, publishes what changed.
  Status StoreRebuiltLayer(std::vector<storage::MappingLogEntry> appended, size_t replayed);
  // After a rebuild that numbered places otherwise than the store: the retired places (kMerged),
  // the stored edges gone (kRemoved), and every edge and live place (kUpdated, or kCreated when new).
  void AnnounceRenumbering(const std::map<uint64_t, uint64_t>& retired, const std::set<uint64_t>& live,
                           const std::set<uint64_t>& stored_ids, const std::set<uint64_t>& stored_edge_ids);
  // Every stored keyframe row's place, a page at a time. Errors: the store's.
  Status ForEachStoredKeyframePlace(const std::function<void(const storage::KeyframePlace&)>& visit);
  // The public id of the place `keyframe` lies in, 0 while it has none (a junction's place).
  uint64_t PublicPlaceOf(const core::KeyframeRef& keyframe);
  // `place` as it is stored: with the MAP category of its keyframes' classifier vectors, or, when
  // none has one, its category guess from objects and shape.
  storage::StoredPlace Categorized(const core::Place& place);
  // Takes a classifier vector into the category layer; the change names its keyframe's place.
  std::vector<core::PlaceChange> TakeCategoryVector(const core::CategoryVector& vector);
  // Drops the vectors of keyframes that have one (a replay: the first stands), so they are not logged.
  void DropRepeatedVectors(std::vector<MappingSample>& samples) const;
  // Applies samples to the segmenter; returns the changes they caused.
  std::vector<core::PlaceChange> Apply(std::vector<MappingSample>& samples);
  // The mapping log entries of `samples`, in their order.
  static std::vector<storage::MappingLogEntry> LogOf(const std::vector<MappingSample>& samples);
  // Stores the state of everything `changes` touched with the step's `log` (one transaction)
  // and publishes one event per entity.
  void Persist(const std::vector<core::PlaceChange>& changes, const std::vector<core::KeyframeRef>& added,
               std::vector<storage::MappingLogEntry> log);

  const std::string map_id_;
  std::unique_ptr<mapping::PlaceSegmenterInterface> segmenter_;
  mapping::PlaceCategoryGuesser categories_;  // names each place as it is stored
  mapping::PlaceCategoryLayer category_layer_;  // ... unless robots' classifier vectors name it
  // Segmenter place and edge ids to the ones clients know (worker thread, after Rebuild).
  PlaceIdTranslation ids_;
  std::unique_ptr<JunctionMapper> junctions_;  // null: no junction layer
  bool unflushed_ = false;  // the segmenter took inputs since its last Flush (worker thread only)
  const ArrivalOrderOptions order_;
  mapping::SampleSequencer sequencer_;  // worker thread only
  storage::MapStoreInterface* const store_;
  const EventSink on_event_;
  const RebuildOptions rebuild_;

  std::mutex mutex_;
  std::condition_variable wakeup_;
  std::condition_variable idle_;
  struct Arrival {
    MappingSample sample;
    mapping::SampleSequencer::Clock::time_point at;  // Submit's time: the sequencer's silence rule
  };
  std::deque<Arrival> queue_;
  uint64_t submitted_ = 0;
  uint64_t processed_ = 0;
  uint64_t settled_ = 0;  // processed_ at the newest quiet point
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_MAPPING_WORKER_H_
