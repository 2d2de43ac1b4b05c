#include "storage/sqlite/map_reader.h"

#include <algorithm>
#include <functional>
#include <string>
#include <map>
#include <utility>

#include "storage/sqlite/blob_codec.h"
#include "storage/sqlite/edge_kind_text.h"

namespace placegraph::storage::sqlite {
namespace {

// Columns x, y, z, qw, qx, qy, qz starting at `first`.
core::Pose PoseAt(const Statement& row, int first) {
  core::Pose pose;
  pose.translation = {row.ColumnDouble(first), row.ColumnDouble(first + 1),
                      row.ColumnDouble(first + 2)};
  pose.rotation = Eigen::Quaterniond(row.ColumnDouble(first + 3), row.ColumnDouble(first + 4),
                                     row.ColumnDouble(first + 5), row.ColumnDouble(first + 6));
  return pose;
}

// One row of load_scan_.
Status DecodeScan(const Statement& row, const std::string& map_id, core::Scan& s) {
  s.map_id = map_id;
  s.robot_id = row.ColumnText(0);
  s.scan_id = row.ColumnUint64(1);
  s.keyframe_id = row.ColumnUint64(2);
  s.stamp_ns = row.ColumnInt64(3);
  s.pose = PoseAt(row, 4);
  s.angle_min_rad = static_cast<float>(row.ColumnDouble(11));
  s.angle_increment_rad = static_cast<float>(row.ColumnDouble(12));
  s.range_max_m = static_cast<float>(row.ColumnDouble(13));
  if (Status d = DecodeFloats(row.ColumnBlob(14), &s.ranges_m); !d.ok()) return d;
  return DecodeFloats(row.ColumnBlob(15), &s.qualities);
}

// One row of load_keyframes_ / load_keyframe_.
Status DecodeKeyframe(const Statement& row, const std::string& map_id, core::Keyframe& keyframe) {
  keyframe.map_id = map_id;
  keyframe.robot_id = row.ColumnText(0);
  keyframe.keyframe_id = row.ColumnUint64(1);
  keyframe.stamp_ns = row.ColumnInt64(2);
  keyframe.pose = PoseAt(row, 3);
  keyframe.tracking = static_cast<core::TrackingState>(row.ColumnInt64(10));
  const std::span<const uint8_t> descriptors = row.ColumnBlob(12);
  keyframe.descriptors.assign(descriptors.begin(), descriptors.end());
  return DecodeLandmarkIds(row.ColumnBlob(11), &keyframe.landmark_ids);
}

// One row of load_keyframe_detections_.
Status DecodeDetectionSet(const Statement& row, const std::string& map_id, core::DetectionSet& d) {
  d.map_id = map_id;
  d.robot_id = row.ColumnText(0);
  d.keyframe_id = row.ColumnUint64(1);
  d.stamp_ns = row.ColumnInt64(2);
  return DecodeDetections(row.ColumnBlob(3), &d.detections);
}

// One row of load_loop_closure_.
Status DecodeLoopClosure(const Statement& row, const std::string& map_id, core::LoopClosure& c) {
  c.map_id = map_id;
  c.robot_id = row.ColumnText(0);
  c.keyframe_id = row.ColumnUint64(1);
  c.matched_robot_id = row.ColumnText(2);
  c.matched_keyframe_id = row.ColumnUint64(3);
  c.relative_pose = PoseAt(row, 4);
  c.score = static_cast<float>(row.ColumnDouble(11));
  return Status::Ok();
}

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

Result<std::unique_ptr<MapReader>> MapReader::Create(std::unique_ptr<Database> db) {
  std::unique_ptr<MapReader> reader(new MapReader(std::move(db)));
  if (Status s = reader->Prepare(); !s.ok()) return s;
  return reader;
}

Status MapReader::Prepare() {
  using Kind = MappingLogEntry::Kind;
  const std::string keyframe_logged = Logged(Kind::kKeyframe, "k");
  const std::string detections_unlogged = "(k.detections IS NOT NULL AND NOT " + Logged(Kind::kDetections, "k") + ")";
  const std::string scan_logged = Logged(Kind::kScan, "s", " AND l.scan_id = s.scan_id");
  // Arrival order is rowid order; "+map_id" keeps SQLite on the rowid, so a page costs a page
  // rather than a sort of the whole map.
  const std::pair<Statement*, std::string> statements[] = {
      // Keyframe totals come from ingest_log (one row per robot), not from counting keyframes.
      {&list_maps_,
       "SELECT m.map_id, m.created_ns, "
       "(SELECT coalesce(sum(l.keyframes_stored), 0) FROM ingest_log l WHERE l.map_id = m.map_id), "
       "(SELECT count(*) FROM robots r WHERE r.map_id = m.map_id), "
       "(SELECT count(*) FROM places p WHERE p.map_id = m.map_id AND p.merged_into IS NULL), "
       "(SELECT count(*) FROM junctions j WHERE j.map_id = m.map_id), "
       "(SELECT count(*) FROM edges e WHERE e.map_id = m.map_id) "
       "FROM maps m ORDER BY m.map_id"},
      {&list_robots_,
       "SELECT r.map_id, r.robot_id, coalesce(l.last_keyframe_id, 0), "
       "coalesce(l.keyframes_stored, 0) FROM robots r LEFT JOIN ingest_log l "
       "USING (map_id, robot_id) ORDER BY r.map_id, r.robot_id"},
      {&tail_keyframes_,
       "SELECT keyframe_id, stamp_ns, x, y, z, qw, qx, qy, qz, tracking, place_id, "
       "length(landmark_ids) / 8, detection_count FROM keyframes "
       "WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id < ?4 ORDER BY keyframe_id DESC LIMIT ?3"},
      {&has_keyframe_,
       "SELECT 1 FROM keyframes WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id = ?3"},
      {&load_keyframes_,
       "SELECT robot_id, keyframe_id, stamp_ns, x, y, z, qw, qx, qy, qz, tracking, "
       "landmark_ids, descriptors FROM keyframes WHERE map_id = ?1 ORDER BY rowid"},
      {&map_exists_, "SELECT 1 FROM maps WHERE map_id = ?1"},
      {&list_places_,
       "SELECT place_id, category, keyframe_count, centroid_x, centroid_y, min_x, min_y, max_x, "
       "max_y, coalesce(merged_into, 0) FROM places WHERE map_id = ?1 AND place_id > ?2 ORDER BY place_id "
       "LIMIT ?3"},
      {&list_place_semantics_,
       "SELECT place_id, class_id, count FROM place_semantics WHERE map_id = ?1 "
       "AND place_id BETWEEN ?2 AND ?3 ORDER BY place_id, count DESC, class_id"},
      {&list_place_edges_,
       "SELECT from_id, to_id FROM edges WHERE map_id = ?1 AND from_kind = 'PLACE' "
       "AND to_kind = 'PLACE' AND (from_id BETWEEN ?2 AND ?3 OR to_id BETWEEN ?2 AND ?3) ORDER BY edge_id"},
      {&list_place_robots_,
       "SELECT DISTINCT place_id, robot_id FROM keyframes WHERE map_id = ?1 "
       "AND place_id BETWEEN ?2 AND ?3 ORDER BY place_id, robot_id"},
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
      {&load_loop_closure_,
       "SELECT robot_id, keyframe_id, matched_robot_id, matched_keyframe_id, x, y, z, qw, qx, qy, qz, score "
       "FROM loop_closures WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id = ?3 AND matched_robot_id = ?4 "
       "AND matched_keyframe_id = ?5"},
      // What the mapping log lacks: a page of keyframes with anything unlogged, each with its
      // unlogged scans (a row each, in arrival order; one row with a NULL scan when none).
      {&unlogged_at_keyframes_,
       "WITH page AS (SELECT k.rowid AS row, k.map_id, k.robot_id, k.keyframe_id, NOT " + keyframe_logged +
           " AS keyframe_unlogged, " + detections_unlogged + " AS detections_unlogged FROM keyframes k "
           "WHERE +k.map_id = ?1 AND k.rowid > ?2 AND (NOT " + keyframe_logged + " OR " + detections_unlogged +
           " OR EXISTS (SELECT 1 FROM scans s WHERE s.map_id = k.map_id AND s.robot_id = k.robot_id AND "
           "s.keyframe_id = k.keyframe_id AND NOT " + scan_logged + ")) ORDER BY k.rowid LIMIT ?3) "
           "SELECT p.row, p.robot_id, p.keyframe_id, p.keyframe_unlogged, p.detections_unlogged, s.scan_id "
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
      {&list_stored_place_edges_,
       "SELECT edge_id, from_id, to_id, kind, length_m, traversals, blocked FROM edges WHERE map_id = ?1 "
       "AND from_kind = 'PLACE' AND to_kind = 'PLACE' ORDER BY edge_id"},
  };
  for (const auto& [statement, sql] : statements) {
    Result<Statement> prepared = db_->Prepare(sql.c_str());
    if (!prepared.ok()) return prepared.status();
    *statement = std::move(*prepared);
  }
  return Status::Ok();
}

void MapReader::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  // Statements first: a connection closes only once its statements are finalized.
  list_maps_ = Statement();
  list_robots_ = Statement();
  tail_keyframes_ = Statement();
  has_keyframe_ = Statement();
  load_keyframes_ = Statement();
  map_exists_ = Statement();
  list_places_ = Statement();
  list_place_semantics_ = Statement();
  list_place_edges_ = Statement();
  list_place_robots_ = Statement();
  load_scan_ = Statement();
  load_mapping_log_ = Statement();
  for (Statement* s : {&load_keyframe_, &load_keyframe_detections_, &load_loop_closure_, &unlogged_at_keyframes_,
                       &unlogged_orphan_scans_, &unlogged_loop_closures_, &list_keyframe_places_,
                       &list_stored_place_edges_}) {
    *s = Statement();
  }
  db_.reset();
}

Status MapReader::CheckOpen() const { return db_ ? Status::Ok() : Unavailable("store is closed"); }

Status MapReader::CheckMapExists(const std::string& map_id) {
  ResetOnExit reset(map_exists_);
  Result<bool> row = map_exists_.BindText(1, map_id).Step();
  if (!row.ok()) return row.status();
  if (!*row) return NotFound("map '" + map_id + "' does not exist");
  return Status::Ok();
}

Result<std::vector<core::MapInfo>> MapReader::ListMaps() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  ResetOnExit reset(list_maps_);
  std::vector<core::MapInfo> maps;
  Status status = ForEachRow(list_maps_, [&maps](Statement& row) {
    maps.push_back(core::MapInfo{std::string(row.ColumnText(0)), row.ColumnInt64(1),
                                 row.ColumnUint64(2), row.ColumnUint64(3), row.ColumnUint64(4),
                                 row.ColumnUint64(5), row.ColumnUint64(6)});
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return maps;
}

Result<std::vector<RobotProgress>> MapReader::ListRobotProgress() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  ResetOnExit reset(list_robots_);
  std::vector<RobotProgress> robots;
  Status status = ForEachRow(list_robots_, [&robots](Statement& row) {
    robots.push_back(RobotProgress{std::string(row.ColumnText(0)), std::string(row.ColumnText(1)),
                                   row.ColumnUint64(2), row.ColumnUint64(3)});
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return robots;
}

Result<std::vector<core::KeyframeInfo>> MapReader::TailKeyframes(const std::string& map_id,
                                                                 const std::string& robot_id, uint32_t limit,
                                                                 uint64_t before_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  std::vector<core::KeyframeInfo> keyframes;
  {
    ResetOnExit reset(tail_keyframes_);
    // Keyframe ids are stored as SQLite's signed 64-bit integers: "no bound" is its maximum.
    const uint64_t bound = before_id == 0 || before_id > uint64_t{INT64_MAX} ? uint64_t{INT64_MAX} : before_id;
    tail_keyframes_.BindText(1, map_id).BindText(2, robot_id).BindInt64(3, limit).BindUint64(4, bound);
    Status status = ForEachRow(tail_keyframes_, [&](Statement& row) {
      core::KeyframeInfo& info = keyframes.emplace_back();
      info.robot_id = robot_id;
      info.keyframe_id = row.ColumnUint64(0);
      info.stamp_ns = row.ColumnInt64(1);
      info.pose = PoseAt(row, 2);
      info.tracking = static_cast<core::TrackingState>(row.ColumnInt64(9));
      info.place_id = row.ColumnIsNull(10) ? 0 : row.ColumnUint64(10);
      info.landmarks = static_cast<uint32_t>(row.ColumnInt64(11));
      info.detections = static_cast<uint32_t>(row.ColumnInt64(12));
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  if (keyframes.empty()) {
    if (Status s = CheckMapExists(map_id); !s.ok()) return s;
  }
  std::reverse(keyframes.begin(), keyframes.end());  // newest first in SQL, oldest first here
  return keyframes;
}

Result<bool> MapReader::HasKeyframe(const std::string& map_id, const std::string& robot_id,
                                    uint64_t keyframe_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  ResetOnExit reset(has_keyframe_);
  return has_keyframe_.BindText(1, map_id).BindText(2, robot_id).BindUint64(3, keyframe_id).Step();
}

Result<std::vector<core::Keyframe>> MapReader::LoadKeyframes(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  std::vector<core::Keyframe> keyframes;
  {
    ResetOnExit reset(load_keyframes_);
    load_keyframes_.BindText(1, map_id);
    Status status = ForEachRow(
        load_keyframes_, [&](Statement& row) { return DecodeKeyframe(row, map_id, keyframes.emplace_back()); });
    if (!status.ok()) return status;
  }
  if (keyframes.empty()) {
    if (Status s = CheckMapExists(map_id); !s.ok()) return s;
  }
  return keyframes;
}

Result<std::vector<core::PlaceInfo>> MapReader::ListPlaces(const std::string& map_id, uint64_t after_id,
                                                           uint32_t limit) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  if (Status s = CheckMapExists(map_id); !s.ok()) return s;
  std::vector<core::PlaceInfo> places;
  std::map<uint64_t, size_t> index;  // place id -> position in places
  {
    ResetOnExit reset(list_places_);
    // SQLite ids are signed 64-bit; LIMIT -1 is no limit.
    list_places_.BindText(1, map_id)
        .BindInt64(2, static_cast<int64_t>(std::min<uint64_t>(after_id, INT64_MAX)))
        .BindInt64(3, limit == 0 ? -1 : static_cast<int64_t>(limit));
    Status status = ForEachRow(list_places_, [&](Statement& row) {
      core::PlaceInfo& p = places.emplace_back();
      p.place_id = row.ColumnUint64(0);
      p.category = row.ColumnText(1);
      p.keyframes = static_cast<uint32_t>(row.ColumnInt64(2));
      p.centroid_x = row.ColumnDouble(3);
      p.centroid_y = row.ColumnDouble(4);
      p.min_x = row.ColumnDouble(5);
      p.min_y = row.ColumnDouble(6);
      p.max_x = row.ColumnDouble(7);
      p.max_y = row.ColumnDouble(8);
      p.merged_into_id = row.ColumnUint64(9);
      index[p.place_id] = places.size() - 1;
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  if (places.empty()) return places;
  // The page's id range bounds the per-place queries below.
  const auto bind_range = [&](Statement& statement) {
    statement.BindText(1, map_id)
        .BindUint64(2, places.front().place_id)
        .BindUint64(3, places.back().place_id);
  };
  auto place = [&](uint64_t id) -> core::PlaceInfo* {
    auto it = index.find(id);
    return it == index.end() ? nullptr : &places[it->second];
  };
  {
    ResetOnExit reset(list_place_semantics_);
    bind_range(list_place_semantics_);
    Status status = ForEachRow(list_place_semantics_, [&](Statement& row) {
      if (core::PlaceInfo* p = place(row.ColumnUint64(0))) {
        p->objects.emplace_back(static_cast<uint16_t>(row.ColumnInt64(1)),
                                static_cast<uint32_t>(row.ColumnInt64(2)));
      }
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  {
    ResetOnExit reset(list_place_edges_);
    bind_range(list_place_edges_);
    Status status = ForEachRow(list_place_edges_, [&](Statement& row) {
      const uint64_t a = row.ColumnUint64(0), b = row.ColumnUint64(1);
      if (core::PlaceInfo* p = place(a)) p->neighbours.push_back(b);
      if (core::PlaceInfo* p = place(b)) p->neighbours.push_back(a);
      return Status::Ok();
    });
    if (!status.ok()) return status;
  }
  ResetOnExit reset(list_place_robots_);
  bind_range(list_place_robots_);
  Status status = ForEachRow(list_place_robots_, [&](Statement& row) {
    if (core::PlaceInfo* p = place(row.ColumnUint64(0))) p->robots.emplace_back(row.ColumnText(1));
    return Status::Ok();
  });
  if (!status.ok()) return status;
  return places;
}

template <typename T>
Result<T> MapReader::LoadOne(Statement& statement, const std::function<void(Statement&)>& bind,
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

Result<core::Scan> MapReader::LoadScan(const std::string& map_id, const std::string& robot_id, uint64_t scan_id) {
  return LoadOne<core::Scan>(
      load_scan_, [&](Statement& s) { s.BindText(1, map_id).BindText(2, robot_id).BindUint64(3, scan_id); },
      [&](const Statement& row, core::Scan& scan) { return DecodeScan(row, map_id, scan); },
      [&] {
        return "map '" + map_id + "' holds no scan " + std::to_string(scan_id) + " of robot '" + robot_id +
               "' taken at a keyframe";
      });
}

Result<core::Keyframe> MapReader::LoadKeyframe(const std::string& map_id, const core::KeyframeRef& keyframe,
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

Result<core::DetectionSet> MapReader::LoadDetections(const std::string& map_id, const core::KeyframeRef& keyframe) {
  return LoadOne<core::DetectionSet>(
      load_keyframe_detections_,
      [&](Statement& s) { s.BindText(1, map_id).BindText(2, keyframe.robot_id).BindUint64(3, keyframe.keyframe_id); },
      [&](const Statement& row, core::DetectionSet& d) { return DecodeDetectionSet(row, map_id, d); },
      [&] {
        return "map '" + map_id + "' holds no detections of keyframe " + std::to_string(keyframe.keyframe_id) +
               " of robot '" + keyframe.robot_id + "'";
      });
}

Result<core::LoopClosure> MapReader::LoadLoopClosure(const std::string& map_id, const core::KeyframeRef& current,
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

Result<MappingLogPage> MapReader::LoadMappingLog(const std::string& map_id, uint64_t after_entry, uint32_t limit) {
  if (limit == 0) return InvalidArgument("a page of the mapping log holds at least one entry");
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  MappingLogPage page;
  page.last_entry = after_entry;
  ResetOnExit reset(load_mapping_log_);
  load_mapping_log_.BindText(1, map_id).BindUint64(2, after_entry).BindInt64(3, limit);
  Status status = ForEachRow(load_mapping_log_, [&](Statement& row) {
    const int64_t kind = row.ColumnInt64(0);
    if (kind < 0 || kind > 4) return Internal("mapping_log holds kind " + std::to_string(kind) + ", not 0..4");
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

Result<UnloggedInputsPage> MapReader::ListUnloggedInputs(const std::string& map_id, UnloggedCursor after,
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

Status MapReader::ListUnloggedStage(const std::string& map_id, UnloggedCursor& at, uint32_t limit,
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
    bool detections_due = false;
    core::KeyframeRef keyframe;
    const auto close_keyframe = [&] {
      if (detections_due) entries.push_back({Kind::kDetections, keyframe, {}});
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

Result<std::vector<KeyframePlace>> MapReader::ListKeyframePlaces(const std::string& map_id, int64_t after_row,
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

Result<std::vector<core::PlaceEdge>> MapReader::ListPlaceEdges(const std::string& map_id) {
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

}  // namespace placegraph::storage::sqlite
