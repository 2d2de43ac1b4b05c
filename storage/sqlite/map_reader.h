// The store's read queries for clients (maps, robots, keyframes, places) on their own connection:
// in WAL mode they read the last committed state and never wait for the writer.
#ifndef PLACEGRAPH_STORAGE_SQLITE_MAP_READER_H_
#define PLACEGRAPH_STORAGE_SQLITE_MAP_READER_H_

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/queries.h"
#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class MapReader {
 public:
  // Takes the (read-only) connection; its file must be at the latest schema version.
  static Result<std::unique_ptr<MapReader>> Create(std::unique_ptr<Database> db);

  // Thread-safe: callers take turns on the one connection (each query is short).
  Result<std::vector<core::MapInfo>> ListMaps();
  Result<std::vector<RobotProgress>> ListRobotProgress();
  Result<std::vector<core::KeyframeInfo>> TailKeyframes(const std::string& map_id, const std::string& robot_id,
                                                        uint32_t limit, uint64_t before_id);
  Result<bool> HasKeyframe(const std::string& map_id, const std::string& robot_id,
                           uint64_t keyframe_id);
  Result<std::vector<core::Keyframe>> LoadKeyframes(const std::string& map_id);
  Result<std::vector<core::PlaceInfo>> ListPlaces(const std::string& map_id, uint64_t after_id, uint32_t limit);
  // The map's category list as created (empty: the default). kNotFound: no such map.
  Result<core::MapCategories> LoadMapCategories(const std::string& map_id);

  // Closes the connection; later queries return kUnavailable. Thread-safe, idempotent.
  void Close();

 private:
  explicit MapReader(std::unique_ptr<Database> db) : db_(std::move(db)) {}
  Status Prepare();
  // NOT_FOUND unless the map exists; for queries whose empty answer would be ambiguous.
  Status CheckMapExists(const std::string& map_id);
  Status CheckOpen() const;

  std::mutex mutex_;
  std::unique_ptr<Database> db_;  // null once closed
  Statement list_maps_, list_robots_, tail_keyframes_, has_keyframe_, load_keyframes_, map_exists_;
  Statement list_places_, list_place_semantics_, list_place_edges_, list_place_robots_, load_map_categories_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_MAP_READER_H_
