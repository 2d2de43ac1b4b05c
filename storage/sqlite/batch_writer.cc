#include "storage/sqlite/batch_writer.h"

#include <algorithm>
#include <chrono>
#include <type_traits>

#include "service/core/log.h"
#include "storage/sqlite/blob_codec.h"

namespace placegraph::storage::sqlite {
namespace {

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

Result<std::unique_ptr<BatchWriter>> BatchWriter::Create(Database* db, SkipCounters* skipped) {
  std::unique_ptr<BatchWriter> writer(new BatchWriter(db, skipped));
  if (Status s = writer->Prepare(); !s.ok()) return s;
  if (Status s = writer->LoadCaches(); !s.ok()) return s;
  auto place_graph_writer = PlaceGraphWriter::Create(db);
  if (!place_graph_writer.ok()) return place_graph_writer.status();
  writer->place_graph_writer_ = std::move(place_graph_writer).value();
  auto junction_layer_writer = JunctionLayerWriter::Create(db);
  if (!junction_layer_writer.ok()) return junction_layer_writer.status();
  writer->junction_layer_writer_ = std::move(junction_layer_writer).value();
  return writer;
}

Status BatchWriter::Prepare() {
  return db_->PrepareEach({
      {&map_exists_, "SELECT 1 FROM maps WHERE map_id = ?1"},
      {&insert_robot_,
       "INSERT INTO robots (map_id, robot_id, first_seen_ns) VALUES (?1, ?2, ?3) "
       "ON CONFLICT (map_id, robot_id) DO NOTHING"},
      {&insert_keyframe_,
       "INSERT INTO keyframes (map_id, robot_id, keyframe_id, stamp_ns, x, y, z, qw, qx, qy, qz, "
       "tracking, landmark_ids, descriptors) "
       "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14) "
       "ON CONFLICT (map_id, robot_id, keyframe_id) DO NOTHING"},
      {&update_detections_,
       "UPDATE keyframes SET detections = ?1, detection_count = ?2 "
       "WHERE map_id = ?3 AND robot_id = ?4 AND keyframe_id = ?5"},
      {&insert_scan_,
       "INSERT INTO scans (map_id, robot_id, scan_id, keyframe_id, stamp_ns, "
       "x, y, z, qw, qx, qy, qz, angle_min, angle_increment, range_max, ranges, qualities) "
       "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17) "
       "ON CONFLICT (map_id, robot_id, scan_id) DO NOTHING"},
      {&insert_loop_closure_,
       "INSERT INTO loop_closures (map_id, robot_id, keyframe_id, matched_robot_id, "
       "matched_keyframe_id, x, y, z, qw, qx, qy, qz, score) "
       "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13) "
       "ON CONFLICT DO NOTHING"},
      // The first vector of a keyframe stands: a replay (or a second one) changes nothing.
      {&update_category_vector_,
       "UPDATE keyframes SET category_vector = ?1, category_stamp_ns = ?2 "
       "WHERE map_id = ?3 AND robot_id = ?4 AND keyframe_id = ?5 AND category_vector IS NULL"},
      {&upsert_ingest_log_,
       "INSERT INTO ingest_log (map_id, robot_id, last_keyframe_id, keyframes_stored, updated_ns) "
       "VALUES (?1, ?2, ?3, ?4, ?5) ON CONFLICT (map_id, robot_id) DO UPDATE SET "
       "last_keyframe_id = excluded.last_keyframe_id, "
       "keyframes_stored = excluded.keyframes_stored, updated_ns = excluded.updated_ns"},
  });
}

Status BatchWriter::LoadCaches() {
  maps_.clear();
  Result<Statement> maps = db_->Prepare("SELECT map_id FROM maps");
  if (!maps.ok()) return maps.status();
  Status status = ForEachRow(*maps, [this](Statement& row) {
    maps_.try_emplace(std::string(row.ColumnText(0)));
    return Status::Ok();
  });
  if (!status.ok()) return status;
  Result<Statement> robots = db_->Prepare(
      "SELECT r.map_id, r.robot_id, coalesce(l.last_keyframe_id, 0), "
      "coalesce(l.keyframes_stored, 0) FROM robots r LEFT JOIN ingest_log l USING (map_id, "
      "robot_id)");
  if (!robots.ok()) return robots.status();
  return ForEachRow(*robots, [this](Statement& row) {
    RobotState& state = maps_[std::string(row.ColumnText(0))][std::string(row.ColumnText(1))];
    state.last_keyframe_id = row.ColumnUint64(2);
    state.keyframes_stored = row.ColumnUint64(3);
    return Status::Ok();
  });
}

Status BatchWriter::Apply(std::vector<QueuedSample>& batch, CommittedBatch* committed) {
  touched_.clear();
  keyframes_inserted_ = 0;
  batch_time_ns_ = NowNs();
  const SkippedSamples skipped_before = skipped_->Read();

  Status status = db_->BeginImmediate();
  for (QueuedSample& item : batch) {
    if (!status.ok()) break;
    status = std::visit([this](auto& sample) { return Write(sample); }, item.sample);
  }
  if (status.ok()) status = WriteIngestLog();
  if (status.ok()) status = db_->Commit();

  if (!status.ok()) {
    db_->Rollback();
    touched_.clear();
    if (Status reloaded = LoadCaches(); !reloaded.ok()) {
      PG_LOG(kError) << "storage: reloading caches after a rollback: " << reloaded.ToString();
    }
    return status;
  }

  committed->robots.clear();
  for (const TouchedRobot& robot : touched_) {
    committed->robots.push_back(RobotProgress{*robot.map_id, *robot.robot_id,
                                              robot.state->last_keyframe_id,
                                              robot.state->keyframes_stored});
    robot.state->in_batch = false;
    robot.state->changed = false;
  }
  committed->keyframes = keyframes_inserted_;
  committed->samples = batch.size();

  const SkippedSamples skipped_after = skipped_->Read();
  const uint64_t unknown_map = skipped_after.unknown_map - skipped_before.unknown_map;
  const uint64_t orphaned = skipped_after.detections_orphaned - skipped_before.detections_orphaned;
  const uint64_t invalid = skipped_after.invalid - skipped_before.invalid;
  if (unknown_map + orphaned + invalid > 0) {
    PG_LOG(kWarning) << "storage: batch skipped " << unknown_map << " samples for unknown maps, "
                     << orphaned << " detection sets whose keyframe is not stored and " << invalid
                     << " invalid keyframes";
  }
  return Status::Ok();
}

void BatchWriter::BindPose(Statement& statement, int first_index, const core::Pose& pose) {
  statement.BindDouble(first_index, pose.translation.x())
      .BindDouble(first_index + 1, pose.translation.y())
      .BindDouble(first_index + 2, pose.translation.z())
      .BindDouble(first_index + 3, pose.rotation.w())
      .BindDouble(first_index + 4, pose.rotation.x())
      .BindDouble(first_index + 5, pose.rotation.y())
      .BindDouble(first_index + 6, pose.rotation.z());
}

Result<BatchWriter::MapEntry*> BatchWriter::FindMap(const std::string& map_id) {
  if (auto map = maps_.find(map_id); map != maps_.end()) return &*map;
  ResetOnExit reset(map_exists_);
  Result<bool> exists = map_exists_.BindText(1, map_id).Step();
  if (!exists.ok()) return exists.status();
  if (!*exists) return static_cast<MapEntry*>(nullptr);
  return &*maps_.try_emplace(map_id).first;
}

Result<bool> BatchWriter::MapKnownOrSkipped(const std::string& map_id) {
  Result<MapEntry*> map = FindMap(map_id);
  if (!map.ok()) return map.status();
  if (*map == nullptr) ++skipped_->unknown_map;
  return *map != nullptr;
}

Result<BatchWriter::TouchedRobot> BatchWriter::RobotFor(const std::string& map_id,
                                                        const std::string& robot_id) {
  Result<MapEntry*> map = FindMap(map_id);
  if (!map.ok()) return map.status();
  if (*map == nullptr) return TouchedRobot{};
  RobotsOfMap& robots = (*map)->second;
  auto robot = robots.find(robot_id);
  if (robot == robots.end()) {
    Status inserted =
        insert_robot_.BindText(1, map_id).BindText(2, robot_id).BindInt64(3, batch_time_ns_).Run();
    if (!inserted.ok()) return inserted;
    robot = robots.try_emplace(robot_id).first;
  }
  return TouchedRobot{&(*map)->first, &robot->first, &robot->second};
}

Status BatchWriter::Write(core::Keyframe& keyframe) {
  if (static_cast<uint8_t>(keyframe.tracking) >
      static_cast<uint8_t>(core::TrackingState::kRelocalized)) {
    ++skipped_->invalid;  // the tracking CHECK would fail the whole batch
    return Status::Ok();
  }
  Result<TouchedRobot> robot = RobotFor(keyframe.map_id, keyframe.robot_id);
  if (!robot.ok()) return robot.status();
  if (robot->state == nullptr) {
    ++skipped_->unknown_map;
    return Status::Ok();
  }
  insert_keyframe_.BindText(1, keyframe.map_id)
      .BindText(2, keyframe.robot_id)
      .BindUint64(3, keyframe.keyframe_id)
      .BindInt64(4, keyframe.stamp_ns);
  BindPose(insert_keyframe_, 5, keyframe.pose);
  insert_keyframe_.BindInt64(12, static_cast<int64_t>(keyframe.tracking))
      .BindBlob(13, LandmarkIdsBlob(keyframe.landmark_ids, &scratch_))
      .BindBlob(14, keyframe.descriptors);
  if (Status s = insert_keyframe_.Run(); !s.ok()) return s;

  RobotState& state = *robot->state;
  if (db_->Changes() == 1) {  // 0: a repeat, which ON CONFLICT DO NOTHING ignored
    ++keyframes_inserted_;
    ++state.keyframes_stored;
    state.last_keyframe_id = std::max(state.last_keyframe_id, keyframe.keyframe_id);
    state.changed = true;
  }
  if (!state.in_batch) {
    state.in_batch = true;
    touched_.push_back(*robot);
  }
  return Status::Ok();
}

Status BatchWriter::Write(core::DetectionSet& detections) {
  EncodeDetections(detections.detections, &scratch_);
  Status s = update_detections_.BindBlob(1, scratch_)
                 .BindInt64(2, static_cast<int64_t>(detections.detections.size()))
                 .BindText(3, detections.map_id)
                 .BindText(4, detections.robot_id)
                 .BindUint64(5, detections.keyframe_id)
                 .Run();
  if (s.ok() && db_->Changes() == 0) ++skipped_->detections_orphaned;
  return s;
}

Status BatchWriter::Write(core::Scan& scan) {
  Result<bool> known = MapKnownOrSkipped(scan.map_id);
  if (!known.ok() || !*known) return known.status();
  insert_scan_.BindText(1, scan.map_id).BindText(2, scan.robot_id).BindUint64(3, scan.scan_id);
  if (scan.keyframe_id == 0) {
    insert_scan_.BindNull(4);
  } else {
    insert_scan_.BindUint64(4, scan.keyframe_id);
  }
  insert_scan_.BindInt64(5, scan.stamp_ns);
  BindPose(insert_scan_, 6, scan.pose);
  return insert_scan_.BindDouble(13, scan.angle_min_rad)
      .BindDouble(14, scan.angle_increment_rad)
      .BindDouble(15, scan.range_max_m)
      .BindBlob(16, FloatsBlob(scan.ranges_m, &scratch_))
      .BindBlob(17, FloatsBlob(scan.qualities, &scratch2_))
      .Run();
}

Status BatchWriter::Write(core::LoopClosure& loop_closure) {
  Result<bool> known = MapKnownOrSkipped(loop_closure.map_id);
  if (!known.ok() || !*known) return known.status();
  insert_loop_closure_.BindText(1, loop_closure.map_id)
      .BindText(2, loop_closure.robot_id)
      .BindUint64(3, loop_closure.keyframe_id)
      .BindText(4, loop_closure.matched_robot_id)
      .BindUint64(5, loop_closure.matched_keyframe_id);
  BindPose(insert_loop_closure_, 6, loop_closure.relative_pose);
  return insert_loop_closure_.BindDouble(13, loop_closure.score).Run();
}

Status BatchWriter::Write(core::CategoryVector& vector) {
  return update_category_vector_.BindBlob(1, FloatsBlob(vector.probabilities, &scratch_))
      .BindInt64(2, vector.stamp_ns)
      .BindText(3, vector.map_id)
      .BindText(4, vector.robot_id)
      .BindUint64(5, vector.keyframe_id)
      .Run();
}

Status BatchWriter::Write(PlaceGraphUpdate& update) {
  Result<bool> known = MapKnownOrSkipped(update.map_id);
  if (!known.ok() || !*known) return known.status();
  if (Status s = place_graph_writer_->Write(update, batch_time_ns_); !s.ok()) return s;
  if (update.junctions.empty()) return Status::Ok();
  return junction_layer_writer_->Write(update.map_id, update.junctions);
}

Status BatchWriter::WriteIngestLog() {
  for (const TouchedRobot& robot : touched_) {
    if (!robot.state->changed) continue;
    Status s = upsert_ingest_log_.BindText(1, *robot.map_id)
                   .BindText(2, *robot.robot_id)
                   .BindUint64(3, robot.state->last_keyframe_id)
                   .BindUint64(4, robot.state->keyframes_stored)
                   .BindInt64(5, batch_time_ns_)
                   .Run();
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace placegraph::storage::sqlite
