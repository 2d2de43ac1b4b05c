// Durable storage of maps: one writer that commits queued samples in batches, and read queries
// for the query workers. The daemon owns one; storage/sqlite/ implements it (CreateSqliteMapStore).
#ifndef PLACEGRAPH_STORAGE_MAP_STORE_INTERFACE_H_
#define PLACEGRAPH_STORAGE_MAP_STORE_INTERFACE_H_

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/core/map_categories.h"
#include "service/core/place_graph.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::storage {

// Where a robot stands in one map: what is durably stored.
struct RobotProgress {
  std::string map_id;
  std::string robot_id;
  uint64_t last_keyframe_id = 0;  // highest stored, 0 when none
  uint64_t keyframes_stored = 0;
};

// Handed to the commit callback after each transaction: the robots whose samples it held.
struct CommittedBatch {
  std::vector<RobotProgress> robots;  // new totals for every robot touched by the batch
  size_t keyframes = 0;               // keyframes inserted by this batch (repeats not counted)
  size_t samples = 0;                 // every queued item the batch committed
};

// A place as the store keeps it: its row and object counts, not its keyframe list (each keyframe
// row names its place), so storing a place costs the same however many keyframes it holds.
struct StoredPlace {
  uint64_t id = 0;
  uint64_t merged_into = 0;  // 0 while live
  std::string category;      // "" when unknown
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::AlignedBox2d extent;
  uint64_t keyframe_count = 0;
  std::array<uint32_t, core::kObjectClassCount> object_counts{};
  std::array<uint32_t, core::kObjectClassCount> object_sightings{};  // keyframes that saw each class
  // The robots' classifier vectors `category` was filtered from (0: guessed from objects and
  // shape) and its posterior probability (schema 11).
  uint32_t category_vectors = 0;
  float category_probability = 0.f;

  static StoredPlace Of(const core::Place& place) {
    return {place.id,     place.merged_into,      place.category,      place.centroid,
            place.extent, place.keyframes.size(), place.object_counts, place.object_sightings};
  }
};

// One input the place segmenter took, in the mapping log: replaying the log in order (with its
// flushes) rebuilds exactly the place layer clients were told of, so place ids survive a restart.
struct MappingLogEntry {
  enum class Kind : uint8_t { kKeyframe = 0, kDetections, kLoopClosure, kFlush, kScan, kCategoryVector };
  Kind kind = Kind::kKeyframe;
  // The keyframe, the detections', scan's or category vector's keyframe, or the closure's current one.
  core::KeyframeRef keyframe;
  core::KeyframeRef matched;   // kLoopClosure: the matched keyframe
  uint64_t scan_id = 0;        // kScan: the scan (a keyframe may have several)
  bool operator==(const MappingLogEntry&) const = default;
};

// One page of a map's mapping log, oldest first.
struct MappingLogPage {
  std::vector<MappingLogEntry> entries;  // empty: the log has no more
  uint64_t last_entry = 0;               // the last entry's number: where the next page starts after
};

// Where a listing of the inputs a mapping log lacks goes on: pass a page's `next` back as it is.
struct UnloggedCursor {
  int stage = 0;          // 0 keyframes (with their scans and detections), 1 scans of keyframes never
                          // stored, 2 loop closures, 3 done
  int64_t after_row = 0;  // the stage's last row listed, in arrival order
};

// A page of the inputs a map stored that its mapping log lacks, as the entries that would log them.
struct UnloggedInputsPage {
  std::vector<MappingLogEntry> entries;  // empty: nothing more is unlogged
  UnloggedCursor next;
};

// A stored keyframe and the place its row names, in arrival order.
struct KeyframePlace {
  int64_t row = 0;  // its position in arrival order: the next page starts after the last one's
  core::KeyframeRef keyframe;
  uint64_t place_id = 0;  // 0: none
  bool operator==(const KeyframePlace&) const = default;
};

// What a mapping step changed in one map's junction layer: the full state of every changed
// junction (with the place it lies in, stored as its MEMBERSHIP edge) and corridor edge (a
// TRAVERSED edge between two junctions), upserted; edge ids as stored (core/junction_graph.h).
struct JunctionLayerUpdate {
  // The map's junctions, corridor edges and membership edges are cleared first (a rebuilt layer).
  bool replaces_layer = false;
  std::vector<core::JunctionInfo> junctions;  // place_id 0: it lies in no place (no membership edge)
  std::vector<uint64_t> removed_junctions;    // with their membership edges
  std::vector<core::CorridorEdgeInfo> edges;
  std::vector<uint64_t> removed_edges;
  std::vector<core::EdgeObject> edge_objects;      // upserted by object_id (a removed edge takes its own)
  std::vector<uint64_t> removed_edge_objects;      // object ids faded or merged away
  // The timed traversals of changed corridor edges, whole (they replace the stored ones, so a
  // replayed step writes the same row again); a removed edge's go with it, and replaces_layer
  // clears every corridor edge's first.
  std::vector<core::TraversalTimes> traversal_times;
  bool empty() const {
    return !replaces_layer && junctions.empty() && removed_junctions.empty() && edges.empty() &&
           removed_edges.empty() && edge_objects.empty() && removed_edge_objects.empty() && traversal_times.empty();
  }
};

// A map's prior junction layer (placegraph import-grid) as imported: forks by index, corridors
// between them by index. Empty when the map has none.
struct PriorLayer {
  std::string source;  // what it was made from
  std::vector<core::PriorJunction> junctions;
  std::vector<core::PriorCorridor> corridors;
};

// A map's junction layer as stored, by id.
struct StoredJunctionLayer {
  std::vector<core::JunctionInfo> junctions;
  std::vector<core::CorridorEdgeInfo> edges;
  std::vector<core::EdgeObject> edge_objects;  // by object id
};

// What a mapping step changed in one map's place layer: the full state of every changed place
// and edge (upserted) and the keyframes whose place changed.
struct PlaceGraphUpdate {
  std::string map_id;
  // A rebuilt layer: the map's places and place edges are cleared before this update is written,
  // and then every keyframe row naming a place it does not hold live loses that place, so nothing
  // of an earlier segmentation outlives it. keyframe_places need list only the keyframes whose
  // stored place is wrong (a rebuild compares them: ListKeyframePlaces), not every keyframe.
  bool replaces_layer = false;
  std::vector<StoredPlace> places;
  std::vector<core::PlaceEdge> edges;
  std::vector<uint64_t> removed_edges;  // edge ids gone (a merge made them loops or twins)
  std::vector<std::pair<core::KeyframeRef, uint64_t>> keyframe_places;  // keyframe -> place id (0: none)
  // The inputs that made this change, in the order the segmenter took them; appended to the
  // map's mapping log in the same transaction as the change (never cleared by replaces_layer).
  std::vector<MappingLogEntry> log;
  // What the same inputs changed in the junction layer (its own replaces_layer).
  JunctionLayerUpdate junctions;
};

// One row of a map's edge table, of any layer: place edges, corridor edges (ids from
// core::kCorridorEdgeIdBase) and junction memberships (core::kMembershipEdgeIdBase + junction id).
// The route handler reads the edges a map event names with it.
struct StoredEdge {
  uint64_t id = 0;
  core::NodeKind from_kind = core::NodeKind::kPlace;
  uint64_t from_id = 0;
  core::NodeKind to_kind = core::NodeKind::kPlace;
  uint64_t to_id = 0;
  double length_m = 0;
  uint32_t traversals = 0;
  bool blocked = false;
};

struct MapStoreOptions {
  // The longest max_batch_delay: acknowledgements wait for the commit, and robots for them.
  static constexpr std::chrono::milliseconds kMaxBatchDelay{60'000};

  std::string path;                     // SQLite file; created when missing
  size_t max_batch_samples = 1000;      // a transaction commits after this many queued items
  // ... or when the oldest waited this long; 0: as soon as the writer is free (no waiting).
  std::chrono::milliseconds max_batch_delay{20};
  size_t max_queue_samples = 100000;    // Enqueue* refuses beyond this (back-pressure)
  bool read_only = false;               // open for queries only (CLI tools, eval)

  // Names the broken rule, opening with the member: path not empty, max_batch_samples >= 1,
  // max_batch_delay in [0, kMaxBatchDelay], max_queue_samples >= max_batch_samples.
  Status Validate() const;
};

class MapStoreInterface {
 public:
  virtual ~MapStoreInterface() = default;

  // Queues a sample for the writer thread; it is committed in a later batch. Thread-safe.
  // Keyframes are upserted on (map_id, robot_id, keyframe_id): a repeat changes nothing.
  // Errors: kUnavailable when the queue is full or the store is closed.
  virtual Status EnqueueKeyframe(core::Keyframe keyframe) = 0;
  virtual Status EnqueueDetections(core::DetectionSet detections) = 0;
  virtual Status EnqueueScan(core::Scan scan) = 0;
  virtual Status EnqueueLoopClosure(core::LoopClosure loop_closure) = 0;
  // Stored with its keyframe's row; the first vector of a keyframe stands (a repeat changes nothing).
  virtual Status EnqueueCategoryVector(core::CategoryVector vector) = 0;

  // Queues a place-layer change of a map that exists; committed in a later batch like samples.
  virtual Status EnqueuePlaceGraphUpdate(PlaceGraphUpdate update) = 0;

  // Called on the writer thread after each committed transaction. Set before the first Enqueue.
  virtual void SetCommitCallback(std::function<void(const CommittedBatch&)> callback) = 0;

  // Blocks until everything queued before the call is committed (or failed). Thread-safe.
  virtual Status Flush() = 0;

  // Runs `reads` (calls of this store's read methods, never its writes or Flush) with no sample or
  // layer commit of this process landing in between, so keyframes, places and junctions agree
  // (edge states and traversal times may be newer); returns what `reads` returns.
  virtual Status ReadConsistently(const std::function<Status()>& reads) = 0;

  // Creates a map (synchronously, committed on return) with its place categories (empty: the
  // default list); kAlreadyExists when it exists (its categories unchanged).
  virtual Status CreateMap(const std::string& map_id, const core::MapCategories& categories = {}) = 0;
  // The map's place categories as created (empty names: the default list). kNotFound: no such map.
  virtual Result<core::MapCategories> LoadMapCategories(const std::string& map_id) = 0;

  // Reads on a separate read-only connection (WAL): never waits for the writer. Thread-safe.
  virtual Result<std::vector<core::MapInfo>> ListMaps() = 0;
  virtual Result<std::vector<RobotProgress>> ListRobotProgress() = 0;
  // The last `limit` keyframes of robot in map with ids below `before_id` (0: no bound), oldest
  // first; a reader pages back through a robot's keyframes with it.
  virtual Result<std::vector<core::KeyframeInfo>> TailKeyframes(const std::string& map_id,
                                                                const std::string& robot_id,
                                                                uint32_t limit, uint64_t before_id = 0) = 0;
  // Whether (map, robot, keyframe id) is stored; ingest tells a replayed repeat (acked again)
  // from a never-stored lower id (a regression, rejected). Added by the lead for ingest.
  virtual Result<bool> HasKeyframe(const std::string& map_id, const std::string& robot_id,
                                   uint64_t keyframe_id) = 0;
  // Every place of a map (merged ones too, with merged_into set), with its object histogram,
  // neighbours over place edges and the robots whose keyframes it holds. kNotFound: no such map.
  // With `after_id` and `limit` (0: no limit), only the page of places with ids above after_id,
  // at most `limit` of them by id: a reply-sized page costs a page, not the whole map.
  virtual Result<std::vector<core::PlaceInfo>> ListPlaces(const std::string& map_id, uint64_t after_id = 0,
                                                          uint32_t limit = 0) = 0;
  // Whole stored keyframes of a map (with descriptors) in arrival (commit) order; for tests and
  // export (a rebuild loads them one at a time: LoadKeyframe).
  virtual Result<std::vector<core::Keyframe>> LoadKeyframes(const std::string& map_id) = 0;

  // Point reads by primary key, so a rebuild holds one input at a time. kNotFound when the map
  // holds no such row.
  // One stored keyframe; without descriptors unless asked (32 bytes per landmark, most of a
  // keyframe: a segmenter that reads landmark ids only has no use for them).
  virtual Result<core::Keyframe> LoadKeyframe(const std::string& map_id, const core::KeyframeRef& keyframe,
                                              bool with_descriptors) = 0;
  // The detections stored with a keyframe (kNotFound too while none arrived).
  virtual Result<core::DetectionSet> LoadDetections(const std::string& map_id, const core::KeyframeRef& keyframe) = 0;
  // The classifier vector stored with a keyframe (kNotFound too while none arrived).
  virtual Result<core::CategoryVector> LoadCategoryVector(const std::string& map_id,
                                                          const core::KeyframeRef& keyframe) = 0;
  // One stored loop closure, by its current and matched keyframes.
  virtual Result<core::LoopClosure> LoadLoopClosure(const std::string& map_id, const core::KeyframeRef& current,
                                                    const core::KeyframeRef& matched) = 0;
  // One stored scan taken at a keyframe, by its row key (also kNotFound when it belongs to no
  // keyframe).
  virtual Result<core::Scan> LoadScan(const std::string& map_id, const std::string& robot_id, uint64_t scan_id) = 0;

  // The map's mapping log entries numbered above `after_entry` (0: from the first), at most
  // `limit` (> 0), oldest first; empty for a map mapped before the log existed.
  virtual Result<MappingLogPage> LoadMappingLog(const std::string& map_id, uint64_t after_entry, uint32_t limit) = 0;
  // The whole log, page by page (tests, tools).
  Result<std::vector<MappingLogEntry>> LoadMappingLog(const std::string& map_id);
  // The stored inputs the map's mapping log lacks (stored before the log existed, or not yet
  // mapped when the daemon stopped), in the order a robot sends them: the keyframes in arrival
  // order, each as itself (if unlogged), its unlogged scans in arrival order, its detections (if
  // unlogged), its category vector (if unlogged); then unlogged scans of keyframes never stored, in arrival order; then unlogged loop
  // closures in arrival order. Scans of no keyframe feed no place and are left out. A page holds
  // the entries of at most `limit` (> 0) keyframes, scans or closures after `after` ({} first).
  virtual Result<UnloggedInputsPage> ListUnloggedInputs(const std::string& map_id, UnloggedCursor after,
                                                        uint32_t limit) = 0;
  // The place each stored keyframe's row names, in arrival order: at most `limit` (> 0) after
  // row `after_row` (0: from the first); empty: no more. A rebuild compares them with its own.
  virtual Result<std::vector<KeyframePlace>> ListKeyframePlaces(const std::string& map_id, int64_t after_row,
                                                                uint32_t limit) = 0;
  // The map's place-to-place edges as stored, by id (a rebuild keeps their ids). Empty for no
  // such map.
  virtual Result<std::vector<core::PlaceEdge>> ListPlaceEdges(const std::string& map_id) = 0;
  // Every stored place of the map, merged ones too, as written, by id: what a rebuild keeps or
  // retires. Empty for no such map.
  virtual Result<std::vector<StoredPlace>> ListStoredPlaces(const std::string& map_id) = 0;

  // The map's junctions (each with the place its membership edge names) and the corridor edges
  // between them, by id. kNotFound: no such map.
  virtual Result<StoredJunctionLayer> ListJunctionLayer(const std::string& map_id) = 0;

  // Point reads for the route graph, by primary key: one edge of any layer, one junction (with the
  // place its membership edge names). nullopt when the map holds no such row. Thread-safe.
  virtual Result<std::optional<StoredEdge>> LoadEdge(const std::string& map_id, uint64_t edge_id) = 0;
  virtual Result<std::optional<core::JunctionInfo>> LoadJunction(const std::string& map_id, uint64_t junction_id) = 0;
  // Replaces the map's prior junction layer in one transaction (an empty layer removes it).
  // Any thread. kNotFound: no such map; kFailedPrecondition: a read-only store.
  virtual Status ReplacePriorLayer(const std::string& map_id, const PriorLayer& layer) = 0;
  // The map's prior junction layer, empty when none was imported. Any thread. kNotFound: no such map.
  virtual Result<PriorLayer> LoadPriorLayer(const std::string& map_id) = 0;

  // What robots and people said of a map's edges (core/edge_state.h), apart from the layers'
  // rows so a rebuilt layer keeps them. Each write commits at once on its own connection (never
  // behind the sample queue). kNotFound: no such map (RemoveEdgeRestriction also: none stored);
  // kFailedPrecondition: read-only store. The edge id is not checked here (the daemon checks it
  // against the map's layers). Thread-safe.
  virtual Status SetEdgeState(const std::string& map_id, const core::EdgeState& state) = 0;
  virtual Result<std::vector<core::EdgeState>> ListEdgeStates(const std::string& map_id) = 0;  // by edge id
  virtual Status SetEdgeRestriction(const std::string& map_id, const core::EdgeRestriction& restriction) = 0;
  virtual Status RemoveEdgeRestriction(const std::string& map_id, const std::string& robot_id, uint64_t edge_id) = 0;
  virtual Result<std::vector<core::EdgeRestriction>> ListEdgeRestrictions(const std::string& map_id) = 0;  // by robot, edge
  virtual Status AddEdgeTraversalTime(const std::string& map_id, uint64_t edge_id, double seconds) = 0;
  // Replaces an edge's traversal times whole (an import restoring them).
  virtual Status SetEdgeTraversalTimes(const std::string& map_id, const core::TraversalTimes& times) = 0;
  virtual Result<std::vector<core::TraversalTimes>> ListEdgeTraversalTimes(const std::string& map_id) = 0;  // by edge id

  // Stops intake, commits what is queued, closes. Idempotent; the destructor calls it.
  virtual Status Close() = 0;
};

}  // namespace placegraph::storage

#endif  // PLACEGRAPH_STORAGE_MAP_STORE_INTERFACE_H_
