#include "bench/ingest/sqlite_floor.h"

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include "storage/map_store_interface.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::bench {
namespace {

constexpr size_t kRowsPerTransaction = 1000;
constexpr size_t kDetectionRecordBytes = 26;  // what the store packs per detection

Status Exec(sqlite3* db, const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    Status s = Internal(std::string("sqlite: ") + (error ? error : "?") + " in " + sql);
    sqlite3_free(error);
    return s;
  }
  return Status::Ok();
}

}  // namespace

Result<double> MeasureSqliteFloor(const std::vector<RobotSamples>& samples,
                                  const std::string& db_path, const std::string& map_id) {
  std::remove(db_path.c_str());
  {
    // The real schema, made by the real migrations.
    storage::MapStoreOptions options;
    options.path = db_path;
    auto store = storage::CreateSqliteMapStore(options);
    if (!store.ok()) return store.status();
    if (Status s = (*store)->CreateMap(map_id); !s.ok()) return s;
    if (Status s = (*store)->Close(); !s.ok()) return s;
  }
  sqlite3* db = nullptr;
  if (sqlite3_open(db_path.c_str(), &db) != SQLITE_OK) return Internal("cannot open " + db_path);
  for (const char* pragma : {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=NORMAL",
                             "PRAGMA foreign_keys=ON"}) {
    if (Status s = Exec(db, pragma); !s.ok()) return s;
  }
  sqlite3_stmt* robot = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO robots (map_id, robot_id, first_seen_ns) VALUES (?1, ?2, 0)",
                     -1, &robot, nullptr);
  for (const auto& r : samples) {
    sqlite3_bind_text(robot, 1, map_id.c_str(), -1, SQLITE_STATIC);
    sqlite3_bind_text(robot, 2, r.robot_id.c_str(), -1, SQLITE_STATIC);
    if (sqlite3_step(robot) != SQLITE_DONE) return Internal(sqlite3_errmsg(db));
    sqlite3_reset(robot);
  }
  sqlite3_finalize(robot);

  sqlite3_stmt* insert = nullptr;
  if (sqlite3_prepare_v2(db,
                         "INSERT INTO keyframes (map_id, robot_id, keyframe_id, stamp_ns, x, y, z, "
                         "qw, qx, qy, qz, tracking, landmark_ids, descriptors, detections, "
                         "detection_count) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, "
                         "?12, ?13, ?14, ?15, ?16)",
                         -1, &insert, nullptr) != SQLITE_OK) {
    return Internal(std::string("sqlite floor: ") + sqlite3_errmsg(db));
  }
  std::vector<unsigned char> landmarks, detections;
  const auto start = std::chrono::steady_clock::now();
  size_t rows = 0;
  Status failure;
  Exec(db, "BEGIN");
  for (const auto& r : samples) {
    for (size_t k = 0; k < r.keyframes.size() && failure.ok(); ++k) {
      const core::Keyframe& kf = r.keyframes[k];
      landmarks.resize(kf.landmark_ids.size() * 8);
      std::memcpy(landmarks.data(), kf.landmark_ids.data(), landmarks.size());  // x86: little-endian
      detections.assign(r.detections[k].detections.size() * kDetectionRecordBytes, 0);
      sqlite3_bind_text(insert, 1, kf.map_id.c_str(), -1, SQLITE_STATIC);
      sqlite3_bind_text(insert, 2, kf.robot_id.c_str(), -1, SQLITE_STATIC);
      sqlite3_bind_int64(insert, 3, static_cast<sqlite3_int64>(kf.keyframe_id));
      sqlite3_bind_int64(insert, 4, kf.stamp_ns);
      const double pose[7] = {kf.pose.translation.x(), kf.pose.translation.y(), kf.pose.translation.z(),
                              kf.pose.rotation.w(),    kf.pose.rotation.x(),    kf.pose.rotation.y(),
                              kf.pose.rotation.z()};
      for (int i = 0; i < 7; ++i) sqlite3_bind_double(insert, 5 + i, pose[i]);
      sqlite3_bind_int(insert, 12, 0);
      sqlite3_bind_blob(insert, 13, landmarks.data(), static_cast<int>(landmarks.size()), SQLITE_STATIC);
      sqlite3_bind_blob(insert, 14, "", 0, SQLITE_STATIC);
      sqlite3_bind_blob(insert, 15, detections.data(), static_cast<int>(detections.size()), SQLITE_STATIC);
      sqlite3_bind_int64(insert, 16, static_cast<sqlite3_int64>(r.detections[k].detections.size()));
      if (sqlite3_step(insert) != SQLITE_DONE) failure = Internal(sqlite3_errmsg(db));
      sqlite3_reset(insert);
      if (++rows % kRowsPerTransaction == 0) {
        Exec(db, "COMMIT");
        Exec(db, "BEGIN");
      }
    }
  }
  Exec(db, "COMMIT");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sqlite3_finalize(insert);
  sqlite3_close(db);
  if (!failure.ok()) return failure;
  return static_cast<double>(rows) / seconds;
}

}  // namespace placegraph::bench
