// MapStoreInterface on one SQLite file: a writer thread commits queued samples in batches on
// the write connection; reads go to a separate read-only connection. Created by the daemon.
#ifndef PLACEGRAPH_STORAGE_SQLITE_SQLITE_MAP_STORE_H_
#define PLACEGRAPH_STORAGE_SQLITE_SQLITE_MAP_STORE_H_

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "storage/map_store_interface.h"
#include "storage/sqlite/batch_writer.h"
#include "storage/sqlite/commit_gate.h"
#include "storage/sqlite/edge_state_store.h"
#include "storage/sqlite/junction_layer_reader.h"
#include "storage/sqlite/route_element_reader.h"
#include "storage/sqlite/prior_layer_store.h"
#include "storage/sqlite/map_reader.h"
#include "storage/sqlite/rebuild_reader.h"
#include "storage/sqlite/sample_queue.h"
#include "storage/sqlite/sqlite_database.h"
#include "storage/sqlite/wal_checkpointer.h"

namespace placegraph::storage::sqlite {

// Knobs of the SQLite store below MapStoreOptions; the defaults suit the daemon, tests shrink
// them to reach the edge cases quickly.
struct SqliteTuning {
  // How long a transaction waits for another connection's write lock.
  std::chrono::milliseconds busy_timeout = kDefaultBusyTimeout;
  // WAL size at which the checkpointer thread copies it back into the file (32 MiB).
  int checkpoint_trigger_pages = 2048;
  // WAL size at which the writer waits for a checkpoint before its next batch (256 MiB): the
  // bound on the WAL while ingest outruns the checkpointer.
  int wal_limit_pages = 16384;
};

class SqliteMapStore final : public MapStoreInterface {
 public:
  // Validates the options, opens (and migrates, unless read-only) the file, starts the writer.
  static Result<std::unique_ptr<SqliteMapStore>> Open(const MapStoreOptions& options,
                                                      const SqliteTuning& tuning = {});
  ~SqliteMapStore() override;

  Status EnqueueKeyframe(core::Keyframe keyframe) override;
  Status EnqueueDetections(core::DetectionSet detections) override;
  Status EnqueueScan(core::Scan scan) override;
  Status EnqueueLoopClosure(core::LoopClosure loop_closure) override;
  Status EnqueueCategoryVector(core::CategoryVector vector) override;
  Status EnqueuePlaceGraphUpdate(PlaceGraphUpdate update) override;
  void SetCommitCallback(std::function<void(const CommittedBatch&)> callback) override;
  // kFailedPrecondition on the writer thread (from the commit callback): it would wait for itself.
  Status Flush() override;
  // Commits of the writer thread (samples, place and junction layers) and of CreateMap wait
  // meanwhile. Edge notes and priors commit on their own connections and may land in between:
  // gating them would deadlock a read waiting for their store's lock held by a commit at the gate.
  Status ReadConsistently(const std::function<Status()>& reads) override;
  // Its own short transaction on its own connection: it never waits for the writer thread
  // (which may be blocked in a commit callback), only, briefly, for the file's write lock.
  Status CreateMap(const std::string& map_id, const core::MapCategories& categories = {}) override;
  Result<core::MapCategories> LoadMapCategories(const std::string& map_id) override;
  Result<std::vector<core::MapInfo>> ListMaps() override;
  Result<std::vector<RobotProgress>> ListRobotProgress() override;
  Result<std::vector<core::KeyframeInfo>> TailKeyframes(const std::string& map_id, const std::string& robot_id,
                                                        uint32_t limit, uint64_t before_id = 0) override;
  Result<bool> HasKeyframe(const std::string& map_id, const std::string& robot_id,
                           uint64_t keyframe_id) override;
  Result<std::vector<core::Keyframe>> LoadKeyframes(const std::string& map_id) override;
  Result<std::vector<core::PlaceInfo>> ListPlaces(const std::string& map_id, uint64_t after_id = 0,
                                                  uint32_t limit = 0) override;
  Result<core::Scan> LoadScan(const std::string& map_id, const std::string& robot_id, uint64_t scan_id) override;
  Result<core::Keyframe> LoadKeyframe(const std::string& map_id, const core::KeyframeRef& keyframe,
                                      bool with_descriptors) override;
  Result<core::DetectionSet> LoadDetections(const std::string& map_id, const core::KeyframeRef& keyframe) override;
  Result<core::LoopClosure> LoadLoopClosure(const std::string& map_id, const core::KeyframeRef& current,
                                            const core::KeyframeRef& matched) override;
  Result<core::CategoryVector> LoadCategoryVector(const std::string& map_id,
                                                  const core::KeyframeRef& keyframe) override;
  using MapStoreInterface::LoadMappingLog;
  Result<MappingLogPage> LoadMappingLog(const std::string& map_id, uint64_t after_entry, uint32_t limit) override;
  Result<UnloggedInputsPage> ListUnloggedInputs(const std::string& map_id, UnloggedCursor after,
                                                uint32_t limit) override;
  Result<std::vector<KeyframePlace>> ListKeyframePlaces(const std::string& map_id, int64_t after_row,
                                                        uint32_t limit) override;
  Result<std::vector<core::PlaceEdge>> ListPlaceEdges(const std::string& map_id) override;
  Result<std::vector<StoredPlace>> ListStoredPlaces(const std::string& map_id) override;
  Result<StoredJunctionLayer> ListJunctionLayer(const std::string& map_id) override;
  Result<std::optional<StoredEdge>> LoadEdge(const std::string& map_id, uint64_t edge_id) override;
  Result<std::optional<core::JunctionInfo>> LoadJunction(const std::string& map_id, uint64_t junction_id) override;
  Status ReplacePriorLayer(const std::string& map_id, const PriorLayer& layer) override;
  Result<PriorLayer> LoadPriorLayer(const std::string& map_id) override;
  Status SetEdgeState(const std::string& map_id, const core::EdgeState& state) override;
  Result<std::vector<core::EdgeState>> ListEdgeStates(const std::string& map_id) override;
  Status SetEdgeRestriction(const std::string& map_id, const core::EdgeRestriction& restriction) override;
  Status RemoveEdgeRestriction(const std::string& map_id, const std::string& robot_id, uint64_t edge_id) override;
  Result<std::vector<core::EdgeRestriction>> ListEdgeRestrictions(const std::string& map_id) override;
  Status AddEdgeTraversalTime(const std::string& map_id, uint64_t edge_id, double seconds) override;
  Status SetEdgeTraversalTimes(const std::string& map_id, const core::TraversalTimes& times) override;
  Result<std::vector<core::TraversalTimes>> ListEdgeTraversalTimes(const std::string& map_id) override;
  // kFailedPrecondition from the commit callback: the writer cannot join itself.
  Status Close() override;

  // What the writer stored nothing for so far (thread-safe; zeros when read-only).
  SkippedSamples skipped() const { return skipped_.Read(); }

 private:
  SqliteMapStore(const MapStoreOptions& options, const SqliteTuning& tuning);
  Status OpenWriter();
  Status Push(Sample sample);
  void RunWriter();
  bool OnWriterThread() const { return std::this_thread::get_id() == writer_id_; }

  const MapStoreOptions options_;
  const SqliteTuning tuning_;
  CommitGate commit_gate_;  // before the connections: they hold a pointer to it
  SampleQueue queue_;
  SkipCounters skipped_;
  std::unique_ptr<Database> write_db_;  // null when read-only; the writer thread's alone
  std::unique_ptr<BatchWriter> writer_;
  std::unique_ptr<WalCheckpointer> checkpointer_;  // null when read-only
  std::unique_ptr<MapReader> reader_;
  std::unique_ptr<RebuildReader> rebuild_reader_;
  std::unique_ptr<JunctionLayerReader> junction_reader_;
  std::unique_ptr<RouteElementReader> route_reader_;
  std::unique_ptr<PriorLayerStore> prior_store_;
  std::unique_ptr<EdgeStateStore> edge_state_store_;
  std::thread writer_thread_;
  std::thread::id writer_id_;  // set once in Open; read by any thread

  std::mutex create_mutex_;              // guards the two below
  std::unique_ptr<Database> create_db_;  // null when read-only or closed
  Statement insert_map_, insert_map_categories_;

  // Called without the mutex held, so a callback may take its caller's locks while another
  // thread holding those calls SetCommitCallback.
  std::mutex callback_mutex_;
  std::shared_ptr<const std::function<void(const CommittedBatch&)>> callback_;

  std::mutex close_mutex_;
  bool closed_ = false;
  Status close_status_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_SQLITE_MAP_STORE_H_
