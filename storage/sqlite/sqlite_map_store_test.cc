// What goes into the store comes back out: keyframes, detections, scans, maps, read-only use.
#include "storage/sqlite/sqlite_map_store.h"

#include <gtest/gtest.h>

#include <fstream>
#include <tuple>

#include "storage/sqlite/blob_codec.h"
#include "storage/sqlite/create_sqlite_map_store.h"
#include "storage/sqlite/sqlite_map_store_fixture.h"

namespace placegraph::storage::sqlite {
namespace {

using std::chrono::milliseconds;

TEST_F(SqliteMapStoreTest, KeyframeComesBackIntact) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  core::Keyframe sent = MakeKeyframe("lab", "r1", 7);
  sent.pose.rotation = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3);  // stored as sent, not normalised
  ASSERT_TRUE(store->EnqueueKeyframe(sent).ok());
  ASSERT_TRUE(store->Flush().ok());

  Result<std::vector<core::Keyframe>> loaded = store->LoadKeyframes("lab");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  ASSERT_EQ(loaded->size(), 1u);
  const core::Keyframe& got = (*loaded)[0];
  EXPECT_EQ(got.map_id, "lab");
  EXPECT_EQ(got.robot_id, "r1");
  EXPECT_EQ(got.keyframe_id, 7u);
  EXPECT_EQ(got.stamp_ns, sent.stamp_ns);
  EXPECT_EQ(got.pose.translation, sent.pose.translation);
  EXPECT_EQ(got.pose.rotation.coeffs(), sent.pose.rotation.coeffs());
  EXPECT_EQ(got.tracking, core::TrackingState::kRelocalized);
  EXPECT_EQ(got.landmark_ids, sent.landmark_ids);
  EXPECT_EQ(got.descriptors, sent.descriptors);
  ASSERT_FALSE(sent.descriptors.empty());
}

TEST_F(SqliteMapStoreTest, RepeatedKeyframeIsStoredAndCountedOnce) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());  // same batch
  ASSERT_TRUE(store->Flush().ok());
  core::Keyframe changed_repeat = MakeKeyframe("lab", "r1", 1);
  changed_repeat.landmark_ids = {999};
  ASSERT_TRUE(store->EnqueueKeyframe(changed_repeat).ok());  // a later batch
  ASSERT_TRUE(store->Flush().ok());

  Result<std::vector<core::Keyframe>> loaded = store->LoadKeyframes("lab");
  ASSERT_EQ(loaded->size(), 1u);
  EXPECT_EQ((*loaded)[0].landmark_ids, MakeKeyframe("lab", "r1", 1).landmark_ids);  // first wins
  // The first two usually share a batch; a loaded writer may take the first alone.
  std::vector<CommittedBatch> batches = log_.batches();
  ASSERT_GE(batches.size(), 2u);
  size_t keyframes = 0, samples = 0;
  for (const CommittedBatch& b : batches) {
    keyframes += b.keyframes;
    samples += b.samples;
  }
  EXPECT_EQ(keyframes, 1u);
  EXPECT_EQ(samples, 3u);
  EXPECT_EQ(batches.back().keyframes, 0u);
  ASSERT_EQ(batches.back().robots.size(), 1u);  // a repeat is acknowledged with the same totals
  EXPECT_EQ(batches.back().robots[0].keyframes_stored, 1u);
  EXPECT_EQ(batches.back().robots[0].last_keyframe_id, 1u);
  EXPECT_EQ((*store->ListMaps())[0].keyframes, 1u);
}

TEST_F(SqliteMapStoreTest, DetectionsJoinTheirKeyframe) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 3)).ok());
  core::DetectionSet set{"lab", "r1", 3, 0, {}};
  set.detections.resize(2);
  set.detections[0].class_id = 72;  // refrigerator
  set.detections[0].confidence = 0.9f;
  set.detections[1].class_id = 56;
  set.detections[1].bearing_rad = -0.4f;
  ASSERT_TRUE(store->EnqueueDetections(set).ok());
  ASSERT_TRUE(store->Flush().ok());

  Result<std::vector<core::KeyframeInfo>> tail = store->TailKeyframes("lab", "r1", 10);
  ASSERT_TRUE(tail.ok());
  ASSERT_EQ(tail->size(), 1u);
  EXPECT_EQ((*tail)[0].detections, 2u);
  EXPECT_EQ((*tail)[0].landmarks, 200u);

  std::unique_ptr<Database> raw = RawConnection();
  Result<Statement> select = raw->Prepare("SELECT detections FROM keyframes WHERE keyframe_id = 3");
  ASSERT_TRUE(*select->Step());
  std::vector<core::Detection> stored;
  ASSERT_TRUE(DecodeDetections(select->ColumnBlob(0), &stored).ok());
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[0].class_id, 72);
  EXPECT_EQ(stored[0].confidence, 0.9f);
  EXPECT_EQ(stored[1].bearing_rad, -0.4f);
}

TEST_F(SqliteMapStoreTest, DetectionsWithoutAKeyframeStoreNothingAndFailNothing) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueDetections(core::DetectionSet{"lab", "r1", 3, 0, {{}}}).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 4)).ok());
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_EQ(store->skipped().detections_orphaned, 1u);
  Result<std::vector<core::KeyframeInfo>> tail = store->TailKeyframes("lab", "r1", 10);
  ASSERT_EQ(tail->size(), 1u);
  EXPECT_EQ((*tail)[0].keyframe_id, 4u);
  EXPECT_EQ((*tail)[0].detections, 0u);
}

TEST_F(SqliteMapStoreTest, SamplesForAnUnknownMapAreSkippedNotFatal) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("nowhere", "r1", 1)).ok());
  core::Scan scan;
  scan.map_id = "nowhere";
  scan.robot_id = "r1";
  ASSERT_TRUE(store->EnqueueScan(scan).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_EQ(store->skipped().unknown_map, 2u);
  EXPECT_EQ(store->LoadKeyframes("lab")->size(), 1u);
  EXPECT_EQ(store->LoadKeyframes("nowhere").status().code(), ErrorCode::kNotFound);
}

TEST_F(SqliteMapStoreTest, KeyframeWithAnUnknownTrackingStateIsSkippedNotFatal) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  core::Keyframe bad = MakeKeyframe("lab", "r1", 1);
  bad.tracking = static_cast<core::TrackingState>(9);  // what a broken robot could send
  ASSERT_TRUE(store->EnqueueKeyframe(bad).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).ok());
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_EQ(store->skipped().invalid, 1u);
  Result<std::vector<core::Keyframe>> loaded = store->LoadKeyframes("lab");
  ASSERT_EQ(loaded->size(), 1u);
  EXPECT_EQ((*loaded)[0].keyframe_id, 2u);
}

TEST_F(SqliteMapStoreTest, ScansAndLoopClosuresAreStoredOnce) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  core::Scan scan;
  scan.map_id = "lab";
  scan.robot_id = "r1";
  scan.scan_id = 5;
  scan.keyframe_id = 0;
  scan.ranges_m = {1.f, 2.f, 3.f};
  scan.qualities = {10.f, 20.f, 30.f};
  core::LoopClosure closure;
  closure.map_id = "lab";
  closure.robot_id = "r1";
  closure.keyframe_id = 9;
  closure.matched_robot_id = "r2";
  closure.matched_keyframe_id = 4;
  closure.score = 0.75f;
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(store->EnqueueScan(scan).ok());
    ASSERT_TRUE(store->EnqueueLoopClosure(closure).ok());
  }
  ASSERT_TRUE(store->Flush().ok());
  std::unique_ptr<Database> raw = RawConnection();
  Result<Statement> select = raw->Prepare(
      "SELECT count(*), keyframe_id IS NULL, ranges, (SELECT count(*) FROM loop_closures) FROM "
      "scans");
  ASSERT_TRUE(*select->Step());
  EXPECT_EQ(select->ColumnInt64(0), 1);
  EXPECT_EQ(select->ColumnInt64(1), 1);  // keyframe 0 means none
  std::vector<float> ranges;
  ASSERT_TRUE(DecodeFloats(select->ColumnBlob(2), &ranges).ok());
  EXPECT_EQ(ranges, scan.ranges_m);
  EXPECT_EQ(select->ColumnInt64(3), 1);
}

// Robot r2's scan 9 (at keyframe 1) arrives before r1's scan 3 (at keyframe 2); r1's scan 4
// between them belongs to no keyframe.
void StoreScansOfTwoRobots(SqliteMapStore* store) {
  const std::tuple<const char*, uint64_t, uint64_t> arrivals[] = {{"r2", 9, 1}, {"r1", 4, 0}, {"r1", 3, 2}};
  for (const auto& [robot, scan_id, keyframe_id] : arrivals) {
    core::Scan scan;
    scan.map_id = "lab";
    scan.robot_id = robot;
    scan.scan_id = scan_id;
    scan.keyframe_id = keyframe_id;
    scan.stamp_ns = 100 + static_cast<int64_t>(scan_id);
    scan.pose = core::Pose::Planar(1.5, -2.0, 0.25);
    scan.angle_min_rad = -1.5f;
    scan.angle_increment_rad = 0.25f;
    scan.range_max_m = 8.f;
    scan.ranges_m = {1.f, 2.f, static_cast<float>(scan_id)};
    scan.qualities = {10.f, 20.f, 30.f};
    ASSERT_TRUE(store->EnqueueScan(scan).ok());
  }
  ASSERT_TRUE(store->Flush().ok());
}

TEST_F(SqliteMapStoreTest, AKeyframeScanLoadsWholeByItsKey) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  StoreScansOfTwoRobots(store.get());
  Result<core::Scan> loaded = store->LoadScan("lab", "r1", 3);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  const core::Scan& s = *loaded;
  EXPECT_EQ(s.map_id, "lab");
  EXPECT_EQ(s.robot_id, "r1");
  EXPECT_EQ(s.scan_id, 3u);
  EXPECT_EQ(s.keyframe_id, 2u);
  EXPECT_EQ(s.stamp_ns, 103);
  EXPECT_DOUBLE_EQ(s.pose.translation.x(), 1.5);
  EXPECT_DOUBLE_EQ(s.pose.translation.y(), -2.0);
  EXPECT_FLOAT_EQ(s.angle_min_rad, -1.5f);
  EXPECT_FLOAT_EQ(s.angle_increment_rad, 0.25f);
  EXPECT_FLOAT_EQ(s.range_max_m, 8.f);
  EXPECT_EQ(s.ranges_m, (std::vector<float>{1.f, 2.f, 3.f}));
  EXPECT_EQ(s.qualities, (std::vector<float>{10.f, 20.f, 30.f}));
  Result<core::Scan> other = store->LoadScan("lab", "r2", 9);
  ASSERT_TRUE(other.ok()) << other.status().ToString();
  EXPECT_EQ(other->ranges_m, (std::vector<float>{1.f, 2.f, 9.f}));
}

TEST_F(SqliteMapStoreTest, LoadScanOfAMissingOrKeyframelessScanIsNotFound) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  StoreScansOfTwoRobots(store.get());
  EXPECT_EQ(store->LoadScan("lab", "r1", 4).status().code(), ErrorCode::kNotFound) << "stored, of no keyframe";
  EXPECT_EQ(store->LoadScan("lab", "r1", 9).status().code(), ErrorCode::kNotFound) << "r2's id, not r1's";
  EXPECT_EQ(store->LoadScan("nowhere", "r2", 9).status().code(), ErrorCode::kNotFound);
  ASSERT_TRUE(store->Close().ok());
  EXPECT_EQ(store->LoadScan("lab", "r1", 3).status().code(), ErrorCode::kUnavailable);
}

TEST_F(SqliteMapStoreTest, CreateMapTwiceIsAlreadyExists) {
  std::unique_ptr<SqliteMapStore> store = Open(OptionsFor(path_));
  ASSERT_TRUE(store->CreateMap("lab").ok());
  Status again = store->CreateMap("lab");
  EXPECT_EQ(again.code(), ErrorCode::kAlreadyExists);
  EXPECT_EQ(again.message(), "map 'lab' already exists");
  EXPECT_EQ(store->CreateMap("").code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(store->ListMaps()->size(), 1u);
}

TEST_F(SqliteMapStoreTest, ListMapsCountsWhatEachMapHolds) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->CreateMap("annex").ok());
  for (uint64_t id = 1; id <= 3; ++id)
    ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r2", 1)).ok());
  ASSERT_TRUE(store->Flush().ok());
  // The mapping layer's tables, written directly until their writers exist.
  ASSERT_TRUE(
      RawConnection()
          ->Execute(
              "INSERT INTO places (map_id, place_id, created_ns, updated_ns, merged_into) "
              "VALUES ('lab', 1, 0, 0, NULL), ('lab', 2, 0, 0, 1);"
              "INSERT INTO junctions VALUES ('lab', 1, 'T', 0, 0, 3), ('lab', 2, 'END', 4, 0, 2);"
              "INSERT INTO edges (map_id, edge_id, from_kind, from_id, to_kind, to_id, kind) "
              "VALUES ('lab', 1, 'JUNCTION', 1, 'JUNCTION', 2, 'TRAVERSED');")
          .ok());
  Result<std::vector<core::MapInfo>> maps = store->ListMaps();
  ASSERT_TRUE(maps.ok()) << maps.status().ToString();
  ASSERT_EQ(maps->size(), 2u);
  EXPECT_EQ((*maps)[0].map_id, "annex");
  EXPECT_EQ((*maps)[0].keyframes, 0u);
  const core::MapInfo& lab = (*maps)[1];
  EXPECT_GT(lab.created_ns, 0);
  EXPECT_EQ(lab.keyframes, 4u);
  EXPECT_EQ(lab.robots, 2u);
  EXPECT_EQ(lab.places, 1u);  // the merged place no longer counts
  EXPECT_EQ(lab.junctions, 2u);
  EXPECT_EQ(lab.edges, 1u);
}

TEST_F(SqliteMapStoreTest, TailKeyframesGivesTheNewestOldestFirst) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  for (uint64_t id = 1; id <= 10; ++id)
    ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", id)).ok());
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r2", 50)).ok());
  ASSERT_TRUE(store->Flush().ok());
  Result<std::vector<core::KeyframeInfo>> tail = store->TailKeyframes("lab", "r1", 3);
  ASSERT_TRUE(tail.ok());
  ASSERT_EQ(tail->size(), 3u);
  EXPECT_EQ((*tail)[0].keyframe_id, 8u);
  EXPECT_EQ((*tail)[2].keyframe_id, 10u);
  EXPECT_EQ((*tail)[2].robot_id, "r1");
  EXPECT_EQ((*tail)[2].pose.translation.x(), 5.0);
  EXPECT_EQ((*tail)[2].place_id, 0u);  // not assigned yet
  // Paging back: the three below id 8, then the last two.
  Result<std::vector<core::KeyframeInfo>> page = store->TailKeyframes("lab", "r1", 3, 8);
  ASSERT_TRUE(page.ok());
  ASSERT_EQ(page->size(), 3u);
  EXPECT_EQ((*page)[0].keyframe_id, 5u);
  EXPECT_EQ((*page)[2].keyframe_id, 7u);
  EXPECT_EQ(store->TailKeyframes("lab", "r1", 3, 3)->size(), 2u);
  EXPECT_TRUE(store->TailKeyframes("lab", "r1", 3, 1)->empty());
  EXPECT_TRUE(store->TailKeyframes("lab", "r9", 3)->empty());
  EXPECT_EQ(store->TailKeyframes("annex", "r1", 3).status().code(), ErrorCode::kNotFound);
}

TEST_F(SqliteMapStoreTest, HasKeyframeTellsStoredFromNeverStored) {
  std::unique_ptr<SqliteMapStore> store = OpenWithMap(OptionsFor(path_));
  ASSERT_TRUE(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 4)).ok());
  ASSERT_TRUE(store->Flush().ok());
  EXPECT_TRUE(store->HasKeyframe("lab", "r1", 4).value());
  EXPECT_FALSE(store->HasKeyframe("lab", "r1", 3).value());
  EXPECT_FALSE(store->HasKeyframe("lab", "r2", 4).value());
  EXPECT_FALSE(store->HasKeyframe("annex", "r1", 4).value());
}

TEST_F(SqliteMapStoreTest, ReadOnlyStoreReadsButRefusesWrites) {
  {
    std::unique_ptr<SqliteMapStore> writer = OpenWithMap(OptionsFor(path_));
    ASSERT_TRUE(writer->EnqueueKeyframe(MakeKeyframe("lab", "r1", 1)).ok());
  }
  MapStoreOptions options = OptionsFor(path_);
  options.read_only = true;
  std::unique_ptr<SqliteMapStore> store = Open(options);
  EXPECT_EQ(store->LoadKeyframes("lab")->size(), 1u);
  EXPECT_EQ(store->EnqueueKeyframe(MakeKeyframe("lab", "r1", 2)).code(),
            ErrorCode::kFailedPrecondition);
  EXPECT_EQ(store->EnqueueDetections({}).code(), ErrorCode::kFailedPrecondition);
  EXPECT_EQ(store->CreateMap("annex").code(), ErrorCode::kFailedPrecondition);
  EXPECT_TRUE(store->Flush().ok());  // nothing was queued
  EXPECT_EQ(store->ListMaps()->size(), 1u);
}

TEST_F(SqliteMapStoreTest, ReadOnlyOpenOfAMissingFileFails) {
  MapStoreOptions options = OptionsFor(dir_.File("missing.db"));
  options.read_only = true;
  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(options);
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), ErrorCode::kNotFound);
  EXPECT_NE(store.status().message().find("missing.db"), std::string::npos);
}

TEST_F(SqliteMapStoreTest, FileThatIsNotADatabaseIsRefused) {
  std::ofstream(path_) << "this is a text file, not SQLite, and long enough to have a header......";
  Result<std::unique_ptr<SqliteMapStore>> store = SqliteMapStore::Open(OptionsFor(path_));
  ASSERT_FALSE(store.ok());
  EXPECT_NE(store.status().message().find("not a database"), std::string::npos)
      << store.status().message();
}

TEST(CreateSqliteMapStore, RefusesInvalidOptions) {
  Result<std::unique_ptr<MapStoreInterface>> store = CreateSqliteMapStore(MapStoreOptions{});
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(store.status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace placegraph::storage::sqlite
