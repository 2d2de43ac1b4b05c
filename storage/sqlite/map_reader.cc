#include "storage/sqlite/map_reader.h"

#include <algorithm>
#include <utility>

#include "storage/sqlite/blob_codec.h"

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

}  // namespace

Result<std::unique_ptr<MapReader>> MapReader::Create(std::unique_ptr<Database> db) {
  std::unique_ptr<MapReader> reader(new MapReader(std::move(db)));
  if (Status s = reader->Prepare(); !s.ok()) return s;
  return reader;
}

Status MapReader::Prepare() {
  const std::pair<Statement*, const char*> statements[] = {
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
       "WHERE map_id = ?1 AND robot_id = ?2 ORDER BY keyframe_id DESC LIMIT ?3"},
      {&has_keyframe_,
       "SELECT 1 FROM keyframes WHERE map_id = ?1 AND robot_id = ?2 AND keyframe_id = ?3"},
      {&load_keyframes_,
       "SELECT robot_id, keyframe_id, stamp_ns, x, y, z, qw, qx, qy, qz, tracking, "
       "landmark_ids, descriptors FROM keyframes WHERE map_id = ?1 "
       "ORDER BY robot_id, keyframe_id"},
      {&map_exists_, "SELECT 1 FROM maps WHERE map_id = ?1"},
  };
  for (const auto& [statement, sql] : statements) {
    Result<Statement> prepared = db_->Prepare(sql);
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
                                                                 const std::string& robot_id,
                                                                 uint32_t limit) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (Status s = CheckOpen(); !s.ok()) return s;
  std::vector<core::KeyframeInfo> keyframes;
  {
    ResetOnExit reset(tail_keyframes_);
    tail_keyframes_.BindText(1, map_id).BindText(2, robot_id).BindInt64(3, limit);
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
    Status status = ForEachRow(load_keyframes_, [&](Statement& row) {
      core::Keyframe& keyframe = keyframes.emplace_back();
      keyframe.map_id = map_id;
      keyframe.robot_id = row.ColumnText(0);
      keyframe.keyframe_id = row.ColumnUint64(1);
      keyframe.stamp_ns = row.ColumnInt64(2);
      keyframe.pose = PoseAt(row, 3);
      keyframe.tracking = static_cast<core::TrackingState>(row.ColumnInt64(10));
      const std::span<const uint8_t> descriptors = row.ColumnBlob(12);
      keyframe.descriptors.assign(descriptors.begin(), descriptors.end());
      return DecodeLandmarkIds(row.ColumnBlob(11), &keyframe.landmark_ids);
    });
    if (!status.ok()) return status;
  }
  if (keyframes.empty()) {
    if (Status s = CheckMapExists(map_id); !s.ok()) return s;
  }
  return keyframes;
}

}  // namespace placegraph::storage::sqlite
