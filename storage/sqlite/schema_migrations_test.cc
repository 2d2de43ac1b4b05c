#include "storage/sqlite/schema_migrations.h"

#include <gtest/gtest.h>

#include "storage/sqlite/blob_codec.h"
#include "storage/sqlite/sqlite_map_store.h"
#include "storage/sqlite/store_test_data.h"

namespace placegraph::storage::sqlite {
namespace {

std::unique_ptr<Database> OpenFile(const std::string& path) {
  Result<std::unique_ptr<Database>> db = Database::Open(path, OpenMode::kReadWrite);
  EXPECT_TRUE(db.ok()) << db.status().ToString();
  return std::move(*db);
}

int VersionOf(const std::string& path) {
  std::unique_ptr<Database> db = OpenFile(path);
  Result<int> version = ReadSchemaVersion(*db);
  EXPECT_TRUE(version.ok()) << version.status().ToString();
  return version.ok() ? *version : -1;
}

int64_t CountRows(Database& db, const std::string& sql) {
  Result<Statement> count = db.Prepare(sql);
  EXPECT_TRUE(count.ok()) << count.status().ToString();
  Result<bool> row = count->Step();
  EXPECT_TRUE(row.ok() && *row);
  return count->ColumnInt64(0);
}

// Rows as a v1 build wrote them: one map, robot r1 with keyframes 1..3, robot r2 with 10.
void WriteV1Rows(Database& db) {
  ASSERT_TRUE(db.Execute("INSERT INTO maps VALUES ('lab', 5);"
                         "INSERT INTO robots VALUES ('lab', 'r1', 6), ('lab', 'r2', 7);")
                  .ok());
  Result<Statement> insert = db.Prepare(
      "INSERT INTO keyframes (map_id, robot_id, keyframe_id, stamp_ns, x, y, z, qw, qx, qy, qz, "
      "tracking, landmark_ids, descriptors) VALUES ('lab', ?1, ?2, 0, ?3, 0, 0, 1, 0, 0, 0, 0, ?4, "
      "x'')");
  ASSERT_TRUE(insert.ok()) << insert.status().ToString();
  std::vector<uint8_t> scratch;
  const std::pair<const char*, uint64_t> rows[] = {{"r1", 1}, {"r1", 2}, {"r1", 3}, {"r2", 10}};
  for (const auto& [robot, id] : rows) {
    const std::vector<uint64_t> landmarks = {id, id + 1};
    ASSERT_TRUE(insert->BindText(1, robot)
                    .BindUint64(2, id)
                    .BindDouble(3, static_cast<double>(id))
                    .BindBlob(4, LandmarkIdsBlob(landmarks, &scratch))
                    .Run()
                    .ok());
  }
}

TEST(SchemaMigrations, VersionsAreConsecutiveFromOne) {
  ASSERT_GE(Migrations().size(), 2u);
  for (size_t i = 0; i < Migrations().size(); ++i) EXPECT_EQ(Migrations()[i].version, int(i + 1));
  EXPECT_EQ(LatestSchemaVersion(), int(Migrations().size()));
}

TEST(SchemaMigrations, NewFileGetsEveryMigrationRecorded) {
  TempDir dir;
  std::unique_ptr<Database> db = OpenFile(dir.File("new.db"));
  ASSERT_TRUE(MigrateTo(*db, LatestSchemaVersion()).ok());
  EXPECT_EQ(*ReadSchemaVersion(*db), LatestSchemaVersion());
  EXPECT_EQ(CountRows(*db, "SELECT count(*) FROM schema_version"), LatestSchemaVersion());
  // Migrating again is a no-op, not a second set of rows or a "table exists" error.
  ASSERT_TRUE(MigrateTo(*db, LatestSchemaVersion()).ok());
  EXPECT_EQ(CountRows(*db, "SELECT count(*) FROM schema_version"), LatestSchemaVersion());
}

TEST(SchemaMigrations, VersionOneHasTheTablesButNoIngestLog) {
  TempDir dir;
  std::unique_ptr<Database> db = OpenFile(dir.File("v1.db"));
  ASSERT_TRUE(MigrateTo(*db, 1).ok());
  EXPECT_EQ(*ReadSchemaVersion(*db), 1);
  EXPECT_EQ(CountRows(*db,
                      "SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name IN "
                      "('maps', 'robots', 'keyframes', 'places', 'place_semantics', "
                      "'junctions', 'edges', 'edge_objects', 'scans', 'loop_closures')"),
            10);
  EXPECT_EQ(CountRows(*db, "SELECT count(*) FROM sqlite_schema WHERE name = 'ingest_log'"), 0);
}

TEST(SchemaMigrations, StoreUpgradesAVersionOneFileAndKeepsItsRows) {
  TempDir dir;
  const std::string path = dir.File("v1.db");
  {
    std::unique_ptr<Database> db = OpenFile(path);
    ASSERT_TRUE(MigrateTo(*db, 1).ok());
    WriteV1Rows(*db);
  }
  {
    Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(OptionsFor(path));
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    Result<std::vector<core::Keyframe>> keyframes = (*store)->LoadKeyframes("lab");
    ASSERT_TRUE(keyframes.ok()) << keyframes.status().ToString();
    ASSERT_EQ(keyframes->size(), 4u);
    EXPECT_EQ((*keyframes)[2].robot_id, "r1");
    EXPECT_EQ((*keyframes)[2].keyframe_id, 3u);
    EXPECT_EQ((*keyframes)[2].landmark_ids, (std::vector<uint64_t>{3, 4}));
    EXPECT_EQ((*keyframes)[2].pose.translation.x(), 3.0);

    // v2's ingest_log was backfilled from the v1 keyframes.
    Result<std::vector<RobotProgress>> progress = (*store)->ListRobotProgress();
    ASSERT_TRUE(progress.ok());
    ASSERT_EQ(progress->size(), 2u);
    EXPECT_EQ((*progress)[0].robot_id, "r1");
    EXPECT_EQ((*progress)[0].last_keyframe_id, 3u);
    EXPECT_EQ((*progress)[0].keyframes_stored, 3u);
    EXPECT_EQ((*progress)[1].last_keyframe_id, 10u);
    EXPECT_EQ((*progress)[1].keyframes_stored, 1u);

    // The writer continues from the backfilled totals.
    ASSERT_TRUE((*store)->EnqueueKeyframe(MakeKeyframe("lab", "r1", 4)).ok());
    ASSERT_TRUE((*store)->EnqueueKeyframe(MakeKeyframe("lab", "r1", 3)).ok());  // a v1 repeat
    ASSERT_TRUE((*store)->Flush().ok());
    progress = (*store)->ListRobotProgress();
    EXPECT_EQ((*progress)[0].last_keyframe_id, 4u);
    EXPECT_EQ((*progress)[0].keyframes_stored, 4u);
  }
  EXPECT_EQ(VersionOf(path), LatestSchemaVersion());
}

TEST(SchemaMigrations, VersionElevenKeepsAVersionTenLogAndTakesCategoryVectorEntries) {
  TempDir dir;
  const std::string path = dir.File("v10.db");
  {
    std::unique_ptr<Database> db = OpenFile(path);
    ASSERT_TRUE(MigrateTo(*db, 10).ok());
    WriteV1Rows(*db);
    ASSERT_TRUE(db->Execute("INSERT INTO mapping_log (entry, map_id, kind, robot_id, keyframe_id, scan_id) VALUES "
                            "(3, 'lab', 0, 'r1', 1, 0), (4, 'lab', 4, 'r1', 1, 12)")
                    .ok());
    EXPECT_FALSE(db->Execute("INSERT INTO mapping_log (map_id, kind) VALUES ('lab', 5)").ok());
  }
  using Kind = MappingLogEntry::Kind;
  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(OptionsFor(path));
  ASSERT_TRUE(store.ok()) << store.status().ToString();
  PlaceGraphUpdate update;
  update.map_id = "lab";
  update.log = {{Kind::kCategoryVector, {"r1", 1}, {}}};
  ASSERT_TRUE((*store)->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE((*store)->Flush().ok());
  auto log = (*store)->LoadMappingLog("lab");
  ASSERT_TRUE(log.ok()) << log.status().ToString();
  const std::vector<MappingLogEntry> expected = {
      {Kind::kKeyframe, {"r1", 1}, {}}, {Kind::kScan, {"r1", 1}, {}, 12}, {Kind::kCategoryVector, {"r1", 1}, {}}};
  EXPECT_EQ(*log, expected);
  Result<core::MapCategories> categories = (*store)->LoadMapCategories("lab");
  ASSERT_TRUE(categories.ok()) << categories.status().ToString();
  EXPECT_TRUE(categories->names.empty()) << "a map older than its list has the default one";
}

TEST(SchemaMigrations, StoreUpgradesAVersionThreeMappingLogKeepingItsOrderAndIndex) {
  TempDir dir;
  const std::string path = dir.File("v3.db");
  {
    std::unique_ptr<Database> db = OpenFile(path);
    ASSERT_TRUE(MigrateTo(*db, 3).ok());
    WriteV1Rows(*db);
    // What a v3 worker logged: keyframe, detections, a closure, a flush (entries 7..10).
    ASSERT_TRUE(db->Execute("INSERT INTO mapping_log (entry, map_id, kind, robot_id, keyframe_id, "
                            "matched_robot_id, matched_keyframe_id) VALUES "
                            "(7, 'lab', 0, 'r1', 1, '', 0), (8, 'lab', 1, 'r1', 1, '', 0), "
                            "(9, 'lab', 2, 'r2', 10, 'r1', 1), (10, 'lab', 3, '', 0, '', 0)")
                    .ok());
    EXPECT_FALSE(db->Execute("INSERT INTO mapping_log (map_id, kind) VALUES ('lab', 4)").ok())
        << "v3 knows no scan entries";
  }
  using Kind = MappingLogEntry::Kind;
  {
    Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(OptionsFor(path));
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    PlaceGraphUpdate update;
    update.map_id = "lab";
    update.log = {{Kind::kScan, {"r1", 2}, {}, 5}};
    ASSERT_TRUE((*store)->EnqueuePlaceGraphUpdate(update).ok());
    ASSERT_TRUE((*store)->Flush().ok());
    auto log = (*store)->LoadMappingLog("lab");
    ASSERT_TRUE(log.ok()) << log.status().ToString();
    const std::vector<MappingLogEntry> expected = {{Kind::kKeyframe, {"r1", 1}, {}},
                                                   {Kind::kDetections, {"r1", 1}, {}},
                                                   {Kind::kLoopClosure, {"r2", 10}, {"r1", 1}},
                                                   {Kind::kFlush, {}, {}},
                                                   {Kind::kScan, {"r1", 2}, {}, 5}};
    EXPECT_EQ(*log, expected);
  }
  EXPECT_EQ(VersionOf(path), LatestSchemaVersion());
  std::unique_ptr<Database> db = OpenFile(path);
  EXPECT_EQ(CountRows(*db, "SELECT count(*) FROM sqlite_schema WHERE type = 'index' AND name = 'mapping_log_by_map' "
                           "AND tbl_name = 'mapping_log'"),
            1);
  EXPECT_EQ(CountRows(*db, "SELECT count(*) FROM sqlite_schema WHERE type = 'index' AND name = 'mapping_log_by_input' "
                           "AND tbl_name = 'mapping_log'"),
            1)
      << "v5 looks the log up by input";
  EXPECT_EQ(CountRows(*db, "SELECT max(entry) FROM mapping_log"), 11) << "new entries follow the copied ones";
  EXPECT_EQ(CountRows(*db, "SELECT count(*) FROM sqlite_schema WHERE name = 'mapping_log_v4'"), 0);
}

TEST(SchemaMigrations, StoreUpgradesAVersionFivePlaceHistogramWithSightingsUnknown) {
  TempDir dir;
  const std::string path = dir.File("v5.db");
  {
    std::unique_ptr<Database> db = OpenFile(path);
    ASSERT_TRUE(MigrateTo(*db, 5).ok());
    WriteV1Rows(*db);
    // A v5 worker's place with 3 chairs.
    ASSERT_TRUE(db->Execute("INSERT INTO places (map_id, place_id, keyframe_count, created_ns, updated_ns) "
                            "VALUES ('lab', 1, 4, 1, 1);"
                            "INSERT INTO place_semantics (map_id, place_id, class_id, count) VALUES ('lab', 1, 56, 3);")
                    .ok());
  }
  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(OptionsFor(path));
  ASSERT_TRUE(store.ok()) << store.status().ToString();
  auto places = (*store)->ListPlaces("lab");
  ASSERT_TRUE(places.ok()) << places.status().ToString();
  ASSERT_EQ(places->size(), 1u);
  EXPECT_EQ((*places)[0].objects, (std::vector<core::ObjectCount>{{56, 3, 0}})) << "kept, its sightings unknown";

  PlaceGraphUpdate update;  // what the daemon's next start writes
  update.map_id = "lab";
  StoredPlace place;
  place.id = 1;
  place.keyframe_count = 4;
  place.object_counts[56] = 3;
  place.object_sightings[56] = 4;
  update.places = {place};
  ASSERT_TRUE((*store)->EnqueuePlaceGraphUpdate(update).ok());
  ASSERT_TRUE((*store)->Flush().ok());
  places = (*store)->ListPlaces("lab");
  ASSERT_TRUE(places.ok());
  EXPECT_EQ((*places)[0].objects, (std::vector<core::ObjectCount>{{56, 3, 4}}));
  EXPECT_EQ(VersionOf(path), LatestSchemaVersion());
}

TEST(SchemaMigrations, NewerFileIsRefusedWithBothVersions) {
  TempDir dir;
  const std::string path = dir.File("future.db");
  {
    std::unique_ptr<Database> db = OpenFile(path);
    ASSERT_TRUE(MigrateTo(*db, LatestSchemaVersion()).ok());
    ASSERT_TRUE(db->Execute("INSERT INTO schema_version VALUES (99, 'from the future', 0)").ok());
  }
  for (bool read_only : {false, true}) {
    MapStoreOptions options = OptionsFor(path);
    options.read_only = read_only;
    Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(options);
    ASSERT_FALSE(store.ok());
    EXPECT_EQ(store.status().code(), ErrorCode::kFailedPrecondition);
    const std::string expected = "has schema version 99, newer than version " +
                                 std::to_string(LatestSchemaVersion()) + " that this build knows";
    EXPECT_NE(store.status().message().find(expected), std::string::npos)
        << store.status().message();
  }
  EXPECT_EQ(VersionOf(path), 99);  // refused, not rewritten
}

TEST(SchemaMigrations, ReadOnlyOpenOfAnOldFileAsksForAMigration) {
  TempDir dir;
  const std::string path = dir.File("v1.db");
  {
    std::unique_ptr<Database> db = OpenFile(path);
    ASSERT_TRUE(MigrateTo(*db, 1).ok());
  }
  MapStoreOptions options = OptionsFor(path);
  options.read_only = true;
  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(options);
  ASSERT_FALSE(store.ok());
  EXPECT_NE(store.status().message().find("open it once read-write to migrate"), std::string::npos)
      << store.status().message();
}

TEST(SchemaMigrations, ForeignDatabaseIsRefused) {
  TempDir dir;
  const std::string path = dir.File("other.db");
  {
    std::unique_ptr<Database> db = OpenFile(path);
    ASSERT_TRUE(db->Execute("CREATE TABLE orders (id INTEGER)").ok());
  }
  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(OptionsFor(path));
  ASSERT_FALSE(store.ok());
  EXPECT_NE(store.status().message().find("not a placegraph store"), std::string::npos)
      << store.status().message();
}

}  // namespace
}  // namespace placegraph::storage::sqlite
