// Writes one batch of queued samples in one transaction on the store's write connection, with
// statements prepared once. Owned and called only by SqliteMapStore's writer thread.
#ifndef PLACEGRAPH_STORAGE_SQLITE_BATCH_WRITER_H_
#define PLACEGRAPH_STORAGE_SQLITE_BATCH_WRITER_H_

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/junction_layer_writer.h"
#include "storage/sqlite/place_graph_writer.h"
#include "storage/sqlite/sample_queue.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

// Samples the writer stored nothing for; they do not fail their batch.
// Skipping, not failing, matters: one bad row would roll back every good sample of its batch.
struct SkippedSamples {
  uint64_t unknown_map = 0;          // keyframes, scans and loop closures for a map not created
  uint64_t detections_orphaned = 0;  // detection sets whose keyframe row does not exist
  uint64_t invalid = 0;              // keyframes the schema would refuse (tracking state)
};

// The running totals of SkippedSamples, owned by the store so they outlive its writer.
struct SkipCounters {
  std::atomic<uint64_t> unknown_map{0};
  std::atomic<uint64_t> detections_orphaned{0};
  std::atomic<uint64_t> invalid{0};
  SkippedSamples Read() const {
    return {unknown_map.load(), detections_orphaned.load(), invalid.load()};
  }
};

class BatchWriter {
 public:
  // `db` must be migrated to the latest schema; `db` and `skipped` must outlive the writer.
  static Result<std::unique_ptr<BatchWriter>> Create(Database* db, SkipCounters* skipped);

  // Stores `batch` in one transaction. On success fills *committed (per-robot totals of every
  // robot with a keyframe in the batch). On failure rolls back and returns the failure; the
  // writer stays usable.
  Status Apply(std::vector<QueuedSample>& batch, CommittedBatch* committed);

 private:
  struct RobotState {
    uint64_t last_keyframe_id = 0;
    uint64_t keyframes_stored = 0;
    bool in_batch = false;  // has a keyframe in the batch being written
    bool changed = false;   // the batch stored a new keyframe for it
  };
  struct TouchedRobot {  // points into maps_; state is null for a map not created
    const std::string* map_id = nullptr;
    const std::string* robot_id = nullptr;
    RobotState* state = nullptr;
  };
  using RobotsOfMap = std::map<std::string, RobotState, std::less<>>;
  using MapEntry = std::pair<const std::string, RobotsOfMap>;  // map id -> its robots

  BatchWriter(Database* db, SkipCounters* skipped) : db_(db), skipped_(skipped) {}
  Status Prepare();
  // Caches of what the file holds: maps, robots rows and their progress. Reloaded after a
  // rolled-back batch, whose changes to them must not survive.
  Status LoadCaches();
  // The cache entry of `map_id`, or null when the map does not exist. Maps are created on
  // another connection (CreateMap must not wait for this thread), so a miss asks the file.
  Result<MapEntry*> FindMap(const std::string& map_id);
  // Whether samples for `map_id` can be stored; counts the sample as skipped when not.
  Result<bool> MapKnownOrSkipped(const std::string& map_id);

  Status Write(core::Keyframe& keyframe);
  Status Write(core::DetectionSet& detections);
  Status Write(core::Scan& scan);
  Status Write(core::LoopClosure& loop_closure);
  Status Write(PlaceGraphUpdate& update);
  Status Write(core::CategoryVector& vector);
  // Inserts the robots row on the robot's first keyframe.
  Result<TouchedRobot> RobotFor(const std::string& map_id, const std::string& robot_id);
  Status WriteIngestLog();
  void BindPose(Statement& statement, int first_index, const core::Pose& pose);

  Database* db_;
  SkipCounters* skipped_;
  std::unique_ptr<PlaceGraphWriter> place_graph_writer_;
  std::unique_ptr<JunctionLayerWriter> junction_layer_writer_;
  Statement map_exists_, insert_robot_, insert_keyframe_, update_detections_, insert_scan_,
      insert_loop_closure_, upsert_ingest_log_, update_category_vector_;

  std::map<std::string, RobotsOfMap, std::less<>> maps_;  // map id -> robot id -> state
  std::vector<TouchedRobot> touched_;
  size_t keyframes_inserted_ = 0;
  int64_t batch_time_ns_ = 0;
  std::vector<uint8_t> scratch_, scratch2_;  // reused blob buffers: no allocation per row
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_BATCH_WRITER_H_
