#include "storage/sqlite/rebuild_reader.h"

#include <map>
#include <string>
#include <utility>

#include "storage/sqlite/edge_kind_text.h"
#include "storage/sqlite/stored_rows.h"

namespace placegraph::storage::sqlite {
namespace {

// SQL: whether the mapping log holds an entry of `kind` for the input in the row aliased `row`
// (its map, robot and keyframe), `narrower` naming it further (a scan's id, a closure's match).
// The mapping_log_by_input index answers it with one probe.
std::string Logged(MappingLogEntry::Kind kind, const std::string& row, const std::string& narrower = "") {
  return "EXISTS (SELECT 1 FROM mapping_log l WHERE l.map_id = " + row + ".map_id AND l.kind = " +
         std::to_string(static_cast<int>(kind)) + " AND l.robot_id = " + row + ".robot_id AND l.keyframe_id = " +
         row + ".keyframe_id" + narrower + ")";
}

constexpr int kUnloggedDone = 3;  // UnloggedCursor::stage once every stage is listed

}  // namespace

Result<std::unique_ptr<RebuildReader>> RebuildReader::Create(std::unique_ptr<Database> db) {
  std::unique_ptr<RebuildReader> reader(new RebuildReader(std::move(db)));
  if (Status s = reader->Prepare(); !s.ok()) return s;
  return reader;
}

Status RebuildReader::Prepare() {
  using Kind = MappingLogEntry::Kind;
  const std::string keyframe_logged = Logged(Kind::kKeyframe, "k");
  const std::string detections_unlogged = "(k.detections IS NOT NULL AND NOT " + Logged(Kind::kDetections, "k") + ")";
  const std::string vector_unlogged =
      "(k.category_vector IS NOT NULL AND NOT " + Logged(Kind::kCategoryVector, "k") + ")";
  const std::string scan_logged = Logged(Kind::kScan, "s", " AND l.scan_id = s.scan_id");
  // Arrival order is rowid order; "+map_id" keeps SQLite on the rowid, so a page costs a page
  // rather than a sort of the whole map.
  return db_->PrepareEach({
      // The primary key (map_id, robot_id, scan_id) finds the row.
      {&load_scan_,
       "SELECT robot_id, scan_id, keyframe_id, stamp_ns, x, y, z, qw, qx, qy, qz, angle_min, angle_increment, "
       "range_max, ranges, qualities FROM scans "
       "WHERE map_id = ?1 AND robot_id = ?2 AND scan_id = ?3 AND keyframe_id IS NOT NULL"},
      {&load_mapping_log_,
       "SELECT kind, robot_id, keyframe_id, matched_robot_id, matched_keyframe_id, scan_id, entry FROM mapping_log "
       "WHERE map_id = ?1 AND entry > ?2 ORDER BY entry LIMIT ?3"},
      // Point reads: the primary keys find the rows.
      {&load_keyframe_,
       "SELECT robot_id, keyframe_id, stamp_ns, x, y, z, qw, qx, qy, qz, tracking, "
       "landmark_ids, CASE WHEN ?4 THEN descriptors END FROM keyframes "
       "WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id = ?3"},
      {&load_keyframe_detections_,
       "SELECT robot_id, keyframe_id, stamp_ns, detections FROM keyframes "
       "WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id = ?3 AND detections IS NOT NULL"},
      {&load_category_vector_,
       "SELECT robot_id, keyframe_id, category_stamp_ns, category_vector FROM keyframes "
       "WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id = ?3 AND category_vector IS NOT NULL"},
      {&load_loop_closure_,
       "SELECT robot_id, keyframe_id, matched_robot_id, matched_keyframe_id, x, y, z, qw, qx, qy, qz, score "
       "FROM loop_closures WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id = ?3 AND matched_robot_id = ?4 "
       "AND matched_keyframe_id = ?5"},
      // What the mapping log lacks: a page of keyframes with anything unlogged, each with its
      // unlogged scans (a row each, in arrival order; one row with a NULL scan when none).
      {&unlogged_at_keyframes_,
       "WITH page AS (SELECT k.rowid AS row, k.map_id, k.robot_id, k.keyframe_id, NOT " + keyframe_logged +
           " AS keyframe_unlogged, " + detections_unlogged + " AS detections_unlogged, " + vector_unlogged +
           " AS vector_unlogged FROM keyframes k "
           "WHERE +k.map_id = ?1 AND k.rowid > ?2 AND (NOT " + keyframe_logged + " OR " + detections_unlogged +
           " OR " + vector_unlogged +
           " OR EXISTS (SELECT 1 FROM scans s WHERE s.map_id = k.map_id AND s.robot_id = k.robot_id AND "
           "s.keyframe_id = k.keyframe_id AND NOT " + scan_logged + ")) ORDER BY k.rowid LIMIT ?3) "
           "SELECT p.row, p.robot_id, p.keyframe_id, p.keyframe_unlogged, p.detections_unlogged, s.scan_id, "
           "p.vector_unlogged "
           "FROM page p LEFT JOIN scans s ON s.map_id = p.map_id AND s.robot_id = p.robot_id AND "
           "s.keyframe_id = p.keyframe_id AND NOT " + scan_logged + " ORDER BY p.row, s.rowid"},
      {&unlogged_orphan_scans_,
       "SELECT s.rowid, s.robot_id, s.scan_id, s.keyframe_id FROM scans s WHERE +s.map_id = ?1 AND s.rowid > ?2 "
       "AND s.keyframe_id IS NOT NULL AND NOT " + scan_logged + " AND NOT EXISTS (SELECT 1 FROM keyframes k "
       "WHERE k.map_id = s.map_id AND k.robot_id = s.robot_id AND k.keyframe_id = s.keyframe_id) "
       "ORDER BY s.rowid LIMIT ?3"},
      {&unlogged_loop_closures_,
       "SELECT c.rowid, c.robot_id, c.keyframe_id, c.matched_robot_id, c.matched_keyframe_id FROM loop_closures c "
       "WHERE +c.map_id = ?1 AND c.rowid > ?2 AND NOT " +
           Logged(Kind::kLoopClosure, "c",
                  " AND l.matched_robot_id = c.matched_robot_id AND l.matched_keyframe_id = c.matched_keyframe_id") +
           " ORDER BY c.rowid LIMIT ?3"},
      {&list_keyframe_places_,
       "SELECT rowid, robot_id, keyframe_id, coalesce(place_id, 0) FROM keyframes WHERE +map_id = ?1 AND rowid > ?2 "
       "ORDER BY rowid LIMIT ?3"},
      {&list_stored_places_,
       "SELECT place_id, coalesce(merged_into, 0), category, centroid_x, centroid_y, min_x, min_y, max_x, max_y, "
       "keyframe_count, category_vectors, category_probability FROM places WHERE map_id = ?1 ORDER BY place_id"},
      {&list_stored_semantics_, "SELECT place_id, class_id, count, sightings FROM place_semantics WHERE map_id = ?1"},
      {&list_stored_place_edges_,
       "SELECT edge_id, from_id, to_id, kind, length_m, traversals, blocked FROM edges WHERE map_id = ?1 "
       "AND from_kind = 'PLACE' AND to_kind = 'PLACE' ORDER BY edge_id"},

  });
}

void RebuildReader::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  // Statements first: a connection closes only once its statements are finalized.
  for (Statement* s : {&load_scan_, &load_keyframe_, &load_keyframe_detections_, &load_loop_closure_, &load_category_vector_,
                       &load_mapping_log_, &unlogged_at_keyframes_, &unlogged_orphan_scans_, &unlogged_loop_closures_,
                       &list_keyframe_places_, &list_stored_place_edges_, &list_stored_places_,
                       &list_stored_semantics_}) {
    *s = Statement();
  }
  db_.reset();
}

Status RebuildReader::CheckOpen() const { return db_ ? Status::Ok() : Unavailable("store is closed"); }

template <typename T>
Result<T> RebuildReader::LoadOne(Statement& statement, const std::function<void(Statement&)>& bind,
                             const std::function<Status(const Statement&, T&)>& decode,
                             const std::function<std::string()>& missing) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  ResetOnExit reset(statement);
  bind(statement);
  Result<bool> row = statement.Step();
  if (!row.ok()) return row.status();
  if (!*row) return NotFound(missing());
  T value;
  if (Status s = decode(statement, value); !s.ok()) return s;
  return value;
}

Result<core::Scan> RebuildReader::LoadScan(const std::string& map_id, const std::string& robot_id, uint64_t scan_id) {
  return LoadOne<core::Scan>(
      load_scan_, [&](Statement& s) { s.BindText(1, map_id).BindText(2, robot_id).BindUint64(3, scan_id); },
      [&](const Statement& row, core::Scan& scan) { return DecodeScan(row, map_id, scan); },
      [&] {
        return "map '" + map_id + "' holds no scan " + std::to_string(scan_id) + " of robot '" + robot_id +
               "' taken at a keyframe";
      });
}

Result<core::Keyframe> RebuildReader::LoadKeyframe(const std::string& map_id, const core::KeyframeRef& keyframe,
                                               bool with_descriptors) {
  return LoadOne<core::Keyframe>(
      load_keyframe_,
      [&](Statement& s) {
        s.BindText(1, map_id).BindText(2, keyframe.robot_id).BindUint64(3, keyframe.keyframe_id);
        s.BindInt64(4, with_descriptors ? 1 : 0);
      },
      [&](const Statement& row, core::Keyframe& k) { return DecodeKeyframe(row, map_id, k); },
      [&] {
        return "map '" + map_id + "' holds no keyframe " + std::to_string(keyframe.keyframe_id) + " of robot '" +
               keyframe.robot_id + "'";
      });
}

Result<core::DetectionSet> RebuildReader::LoadDetections(const std::string& map_id, const core::KeyframeRef& keyframe) {
  return LoadOne<core::DetectionSet>(
      load_keyframe_detections_,
      [&](Statement& s) { s.BindText(1, map_id).BindText(2, keyframe.robot_id).BindUint64(3, keyframe.keyframe_id); },
      [&](const Statement& row, core::DetectionSet& d) { return DecodeDetectionSet(row, map_id, d); },
      [&] {
        return "map '" + map_id + "' holds no detections of keyframe " + std::to_string(keyframe.keyframe_id) +
               " of robot '" + keyframe.robot_id + "'";
      });
}

Result<core::CategoryVector> RebuildReader::LoadCategoryVector(const std::string& map_id,
                                                              const core::KeyframeRef& keyframe) {
  return LoadOne<core::CategoryVector>(
      load_category_vector_,
      [&](Statement& s) { s.BindText(1, map_id).BindText(2, keyframe.robot_id).BindUint64(3, keyframe.keyframe_id); },
      [&](const Statement& row, core::CategoryVector& v) { return DecodeCategoryVector(row, map_id, v); },
      [&] {
        return "map '" + map_id + "' holds no category vector of keyframe " + std::to_string(keyframe.keyframe_id) +
               " of robot '" + keyframe.robot_id + "'";
      });
}

Result<core::LoopClosure> RebuildReader::LoadLoopClosure(const std::string& map_id, const core::KeyframeRef& current,
                                                     const core::KeyframeRef& matched) {
  return LoadOne<core::LoopClosure>(
      load_loop_closure_,
      [&](Statement& s) {
        s.BindText(1, map_id).BindText(2, current.robot_id).BindUint64(3, current.keyframe_id);
        s.BindText(4, matched.robot_id).BindUint64(5, matched.keyframe_id);
      },
      [&](const Statement& row, core::LoopClosure& c) { return DecodeLoopClosure(row, map_id, c); },
      [&] {
        return "map '" + map_id + "' holds no loop closure from " + current.robot_id + "/" +
               std::to_string(current.keyframe_id) + " to " + matched.robot_id + "/" +
               std::to_string(matched.keyframe_id);
      });
}

Result<MappingLogPage> RebuildReader::LoadMappingLog(const std::string& map_id, uint64_t after_entry, uint32_t limit) {
  if (limit == 0) return InvalidArgument("a page of the mapping log holds at least one entry");
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  MappingLogPage page;
  page.last_entry = after_entry;
  ResetOnExit reset(load_mapping_log_);
  load_mapping_log_.BindText(1, map_id).BindUint64(2, after_entry).BindInt64(3, limit);
  Status status = ForEachRow(load_mapping_log_, [&](Statement& row) {
    const int64_t kind = row.ColumnInt64(0);
    if (kind < 0 || kind > 5) return Internal("mapping_log holds kind " + std::to_string(kind) + ", not 0..5");
    page.entries.push_back({static_cast<MappingLogEntry::Kind>(kind),
                            core::KeyframeRef{std::string(row.ColumnText(1)), row.ColumnUint64(2)},
                            core::KeyframeRef{std::string(row.ColumnText(3)), row.ColumnUint64(4)},
                            row.ColumnUint64(5)});
    page.last_entry = row.ColumnUint64(6);
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return page;
}

Result<UnloggedInputsPage> RebuildReader::ListUnloggedInputs(const std::string& map_id, UnloggedCursor after,
                                                         uint32_t limit) {
  if (limit == 0) return InvalidArgument("a page of unlogged inputs holds at least one");
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  UnloggedInputsPage page;
  page.next = after;
  // A stage with nothing left hands over to the next, so only the end gives an empty page.
  while (page.entries.empty() && page.next.stage < kUnloggedDone) {
    if (Status s = ListUnloggedStage(map_id, page.next, limit, page.entries); !s.ok()) return s;
  }
  return page;
}

Status RebuildReader::ListUnloggedStage(const std::string& map_id, UnloggedCursor& at, uint32_t limit,
                                    std::vector<MappingLogEntry>& entries) {
  using Kind = MappingLogEntry::Kind;
  const auto bind_page = [&](Statement& statement) {
    statement.BindText(1, map_id).BindInt64(2, at.after_row).BindInt64(3, limit);
  };
  uint32_t rows = 0;
  Status status;
  if (at.stage == 0) {
    // Rows come grouped by keyframe: the keyframe (if unlogged) at its first row, a scan per row,
    // its detections (if unlogged) once the next keyframe's rows begin: a robot's order.
    bool detections_due = false, vector_due = false;
    core::KeyframeRef keyframe;
    const auto close_keyframe = [&] {
      if (detections_due) entries.push_back({Kind::kDetections, keyframe, {}});
      if (vector_due) entries.push_back({Kind::kCategoryVector, keyframe, {}});
    };
    ResetOnExit reset(unlogged_at_keyframes_);
    bind_page(unlogged_at_keyframes_);
    status = ForEachRow(unlogged_at_keyframes_, [&](Statement& row) {
      if (rows == 0 || row.ColumnInt64(0) != at.after_row) {
        close_keyframe();
        at.after_row = row.ColumnInt64(0);
        keyframe = {std::string(row.ColumnText(1)), row.ColumnUint64(2)};
        if (row.ColumnInt64(3) != 0) entries.push_back({Kind::kKeyframe, keyframe, {}});
        detections_due = row.ColumnInt64(4) != 0;
        vector_due = row.ColumnInt64(6) != 0;
        ++rows;
      }
      if (!row.ColumnIsNull(5)) entries.push_back({Kind::kScan, keyframe, {}, row.ColumnUint64(5)});
      return Status::Ok();
    });
    if (!status.ok()) return status;
    close_keyframe();
  } else {
    Statement& statement = at.stage == 1 ? unlogged_orphan_scans_ : unlogged_loop_closures_;
    ResetOnExit reset(statement);
    bind_page(statement);
    status = ForEachRow(statement, [&](Statement& row) {
      const core::KeyframeRef keyframe{std::string(row.ColumnText(1)), row.ColumnUint64(at.stage == 1 ? 3 : 2)};
      if (at.stage == 1) {
        entries.push_back({Kind::kScan, keyframe, {}, row.ColumnUint64(2)});
      } else {
        entries.push_back({Kind::kLoopClosure, keyframe, {std::string(row.ColumnText(3)), row.ColumnUint64(4)}});
      }
      at.after_row = row.ColumnInt64(0);
      ++rows;
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  if (rows < limit) at = UnloggedCursor{at.stage + 1, 0};
  return Status::Ok();
}

Result<std::vector<KeyframePlace>> RebuildReader::ListKeyframePlaces(const std::string& map_id, int64_t after_row,
                                                                 uint32_t limit) {
  if (limit == 0) return InvalidArgument("a page of keyframe places holds at least one");
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  std::vector<KeyframePlace> places;
  ResetOnExit reset(list_keyframe_places_);
  list_keyframe_places_.BindText(1, map_id).BindInt64(2, after_row).BindInt64(3, limit);
  Status status = ForEachRow(list_keyframe_places_, [&](Statement& row) {
    places.push_back({row.ColumnInt64(0), {std::string(row.ColumnText(1)), row.ColumnUint64(2)}, row.ColumnUint64(3)});
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return places;
}

Result<std::vector<core::PlaceEdge>> RebuildReader::ListPlaceEdges(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  std::vector<core::PlaceEdge> edges;
  ResetOnExit reset(list_stored_place_edges_);
  list_stored_place_edges_.BindText(1, map_id);
  Status status = ForEachRow(list_stored_place_edges_, [&](Statement& row) {
    core::PlaceEdge& e = edges.emplace_back();
    e.id = row.ColumnUint64(0);
    e.from = row.ColumnUint64(1);
    e.to = row.ColumnUint64(2);
    e.kind = EdgeKindOfText(row.ColumnText(3));
    e.length_m = row.ColumnDouble(4);
    e.traversals = static_cast<uint32_t>(row.ColumnInt64(5));
    e.blocked = row.ColumnInt64(6) != 0;
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return edges;
}

Result<std::vector<StoredPlace>> RebuildReader::ListStoredPlaces(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  std::vector<StoredPlace> places;
  std::map<uint64_t, size_t> index;  // place id -> position in places
  {
    ResetOnExit reset(list_stored_places_);
    list_stored_places_.BindText(1, map_id);
    Status status = ForEachRow(list_stored_places_, [&](Statement& row) {
      StoredPlace& p = places.emplace_back();
      p.id = row.ColumnUint64(0);
      p.merged_into = row.ColumnUint64(1);
      p.category = row.ColumnText(2);
      p.centroid = {row.ColumnDouble(3), row.ColumnDouble(4)};
      p.extent = Eigen::AlignedBox2d(Eigen::Vector2d(row.ColumnDouble(5), row.ColumnDouble(6)),
                                     Eigen::Vector2d(row.ColumnDouble(7), row.ColumnDouble(8)));
      p.keyframe_count = row.ColumnUint64(9);
      p.category_vectors = static_cast<uint32_t>(row.ColumnInt64(10));
      p.category_probability = static_cast<float>(row.ColumnDouble(11));
      index[p.id] = places.size() - 1;
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  ResetOnExit reset(list_stored_semantics_);
  list_stored_semantics_.BindText(1, map_id);
  Status status = ForEachRow(list_stored_semantics_, [&](Statement& row) {
    auto it = index.find(row.ColumnUint64(0));
    const int64_t class_id = row.ColumnInt64(1);
    if (it != index.end() && class_id >= 0 && class_id < core::kObjectClassCount) {
      places[it->second].object_counts[static_cast<size_t>(class_id)] = static_cast<uint32_t>(row.ColumnInt64(2));
      places[it->second].object_sightings[static_cast<size_t>(class_id)] = static_cast<uint32_t>(row.ColumnInt64(3));
    }
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return places;
}

}  // namespace placegraph::storage::sqlite
