// The reads a restart's rebuild makes, on their own connection: stored inputs by their keys, the
// mapping log page by page, what the log lacks, the keyframes' stored places and the place edges.
#ifndef PLACEGRAPH_STORAGE_SQLITE_REBUILD_READER_H_
#define PLACEGRAPH_STORAGE_SQLITE_REBUILD_READER_H_

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"
#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class RebuildReader {
 public:
  // Takes the (read-only) connection; its file must be at the latest schema version.
  static Result<std::unique_ptr<RebuildReader>> Create(std::unique_ptr<Database> db);

  // Thread-safe: callers take turns on the one connection. As MapStoreInterface documents them.
  Result<core::Scan> LoadScan(const std::string& map_id, const std::string& robot_id, uint64_t scan_id);
  Result<core::Keyframe> LoadKeyframe(const std::string& map_id, const core::KeyframeRef& keyframe,
                                      bool with_descriptors);
  Result<core::DetectionSet> LoadDetections(const std::string& map_id, const core::KeyframeRef& keyframe);
  Result<core::CategoryVector> LoadCategoryVector(const std::string& map_id, const core::KeyframeRef& keyframe);
  Result<core::LoopClosure> LoadLoopClosure(const std::string& map_id, const core::KeyframeRef& current,
                                            const core::KeyframeRef& matched);
  Result<MappingLogPage> LoadMappingLog(const std::string& map_id, uint64_t after_entry, uint32_t limit);
  Result<UnloggedInputsPage> ListUnloggedInputs(const std::string& map_id, UnloggedCursor after, uint32_t limit);
  Result<std::vector<KeyframePlace>> ListKeyframePlaces(const std::string& map_id, int64_t after_row, uint32_t limit);
  Result<std::vector<core::PlaceEdge>> ListPlaceEdges(const std::string& map_id);
  Result<std::vector<StoredPlace>> ListStoredPlaces(const std::string& map_id);

  // Closes the connection; later queries return kUnavailable. Thread-safe, idempotent.
  void Close();

 private:
  explicit RebuildReader(std::unique_ptr<Database> db) : db_(std::move(db)) {}
  Status Prepare();
  Status CheckOpen() const;
  // Runs `statement` (bound by `bind`) under the lock for one `decode`d row; kNotFound with
  // `missing()` when there is none.
  template <typename T>
  Result<T> LoadOne(Statement& statement, const std::function<void(Statement&)>& bind,
                    const std::function<Status(const Statement&, T&)>& decode,
                    const std::function<std::string()>& missing);
  // ListUnloggedInputs' stage `at.stage` from `at.after_row`: appends the entries of at most
  // `limit` rows and moves `at` past them, to the next stage once this one has no more. Lock held.
  Status ListUnloggedStage(const std::string& map_id, UnloggedCursor& at, uint32_t limit,
                           std::vector<MappingLogEntry>& entries);

  std::mutex mutex_;
  std::unique_ptr<Database> db_;  // null once closed
  Statement load_scan_, load_keyframe_, load_keyframe_detections_, load_loop_closure_, load_mapping_log_,
      load_category_vector_;
  Statement unlogged_at_keyframes_, unlogged_orphan_scans_, unlogged_loop_closures_, list_keyframe_places_,
      list_stored_place_edges_, list_stored_places_, list_stored_semantics_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_REBUILD_READER_H_
