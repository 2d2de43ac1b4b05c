// Writes a JunctionLayerUpdate (junctions, their membership edges, corridor edges and their traversal
// times, edge objects) inside the writer's open transaction. Owned by BatchWriter beside
// PlaceGraphWriter; statements prepared once.
#ifndef PLACEGRAPH_STORAGE_SQLITE_JUNCTION_LAYER_WRITER_H_
#define PLACEGRAPH_STORAGE_SQLITE_JUNCTION_LAYER_WRITER_H_

#include <memory>
#include <string>

#include "service/core/status.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/sqlite_database.h"

namespace placegraph::storage::sqlite {

class JunctionLayerWriter {
 public:
  static Result<std::unique_ptr<JunctionLayerWriter>> Create(Database* db);

  // The map must exist (the caller checks). Upserts; a repeat of the same update is a no-op.
  Status Write(const std::string& map_id, const JunctionLayerUpdate& update);

 private:
  explicit JunctionLayerWriter(Database* db) : db_(db) {}
  Status Prepare();
  Status WriteJunction(const std::string& map_id, const core::JunctionInfo& junction);
  Status WriteEdgeObject(const std::string& map_id, const core::EdgeObject& object);

  Database* db_;
  Statement upsert_junction_, delete_junction_, upsert_membership_, delete_membership_, upsert_corridor_;
  Statement delete_edge_, clear_junctions_, clear_junction_edges_, delete_edge_object_, insert_edge_object_;
  Statement upsert_times_, delete_times_, clear_corridor_times_;
};

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_JUNCTION_LAYER_WRITER_H_
