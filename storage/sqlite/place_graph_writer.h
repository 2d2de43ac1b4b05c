// Writes a PlaceGraphUpdate (places, their object counts, place edges, keyframe places) inside
// the writer's open transaction. Owned by BatchWriter; statements prepared once.
#ifndef PLACEGRAPH_STORAGE_SQLITE_PLACE_GRAPH_WRITER_H_
#define PLACEGRAPH_STORAGE_SQLITE_PLACE_GRAPH_WRITER_H_

#include <memory>

#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class PlaceGraphWriter {
 public:
  static Result<std::unique_ptr<PlaceGraphWriter>> Create(Database* db);

  // The map must exist (the caller checks). Upserts (replacing the map's places and place edges,
  // and clearing keyframe places they no longer hold, when the update replaces the layer); a
  // repeat of the same update is a no-op.
  Status Write(const PlaceGraphUpdate& update, int64_t now_ns);

 private:
  explicit PlaceGraphWriter(Database* db) : db_(db) {}
  Status Prepare();
  Status WritePlace(const std::string& map_id, const StoredPlace& place, int64_t now_ns);
  Status WriteEdge(const std::string& map_id, const core::PlaceEdge& edge);

  Database* db_;
  Statement upsert_place_, clear_semantics_, insert_semantics_, upsert_edge_, set_keyframe_place_;
  Statement delete_edge_, clear_place_edges_, clear_places_, clear_stale_keyframe_places_, append_log_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_PLACE_GRAPH_WRITER_H_
