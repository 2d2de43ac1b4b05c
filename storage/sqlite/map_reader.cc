#include "storage/sqlite/map_reader.h"

#include <algorithm>
#include <functional>
#include <string>
#include <map>
#include <utility>

#include "storage/sqlite/category_list_text.h"
#include "storage/sqlite/stored_rows.h"

namespace placegraph::storage::sqlite {

Result<std::unique_ptr<MapReader>> MapReader::Create(std::unique_ptr<Database> db) {
  std::unique_ptr<MapReader> reader(new MapReader(std::move(db)));
  if (Status s = reader->Prepare(); !s.ok()) return s;
  return reader;
}

Status MapReader::Prepare() {
  return db_->PrepareEach({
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
       "max_y, coalesce(merged_into, 0), category_vectors, category_probability FROM places "
       "WHERE map_id = ?1 AND place_id > ?2 ORDER BY place_id LIMIT ?3"},
      {&load_map_categories_, "SELECT names, prior FROM map_categories WHERE map_id = ?1"},
      {&list_place_semantics_,
       "SELECT place_id, class_id, count, sightings FROM place_semantics WHERE map_id = ?1 "
       "AND place_id BETWEEN ?2 AND ?3 ORDER BY place_id, count DESC, class_id"},
      {&list_place_edges_,
       "SELECT from_id, to_id FROM edges WHERE map_id = ?1 AND from_kind = 'PLACE' "
       "AND to_kind = 'PLACE' AND (from_id BETWEEN ?2 AND ?3 OR to_id BETWEEN ?2 AND ?3) ORDER BY edge_id"},
      {&list_place_robots_,
       "SELECT DISTINCT place_id, robot_id FROM keyframes WHERE map_id = ?1 "
       "AND place_id BETWEEN ?2 AND ?3 ORDER BY place_id, robot_id"},
  });
}

void MapReader::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  // Statements first: a connection closes only once its statements are finalized.
  for (Statement* s : {&list_maps_, &list_robots_, &tail_keyframes_, &has_keyframe_, &load_keyframes_, &map_exists_,
                       &list_places_, &list_place_semantics_, &list_place_edges_, &list_place_robots_,
                       &load_map_categories_}) {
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

Result<core::MapCategories> MapReader::LoadMapCategories(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  if (Status s = CheckMapExists(map_id); !s.ok()) return s;
  ResetOnExit reset(load_map_categories_);
  Result<bool> row = load_map_categories_.BindText(1, map_id).Step();
  if (!row.ok()) return row.status();
  core::MapCategories categories;
  if (!*row) return categories;  // created with the default list
  categories.names = SplitCategoryNames(load_map_categories_.ColumnText(0));
  Result<std::vector<double>> prior = SplitCategoryPrior(load_map_categories_.ColumnText(1));
  if (!prior.ok()) return prior.status();
  categories.prior = std::move(*prior);
  return categories;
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
      p.category_vectors = static_cast<uint32_t>(row.ColumnInt64(10));
      p.category_probability = static_cast<float>(row.ColumnDouble(11));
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
        p->objects.push_back({static_cast<uint16_t>(row.ColumnInt64(1)), static_cast<uint32_t>(row.ColumnInt64(2)),
                              static_cast<uint32_t>(row.ColumnInt64(3))});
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

}  // namespace placegraph::storage::sqlite
