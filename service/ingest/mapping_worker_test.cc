// The mapping worker on a real SQLite file, fed by the real ingest pipeline as in the daemon.
#include "service/ingest/mapping_worker.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <filesystem>
#include <iterator>
#include <map>
#include <numbers>
#include <memory>
#include <optional>
#include <string>
#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include "service/core/coco_classes.h"
#include "service/ingest/ingest_pipeline.h"
#include "service/mapping/place_segmenter_factory.h"
#include "service/mapping/st360/test_scans.h"
#include "storage/map_store_interface.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::ingest {
namespace {

// The real segmenter, noting each input it takes ("keyframe r1/2", "scan r1#12@2", "flush"...):
// the order the worker feeds it is what a restart must repeat.
class RecordingSegmenter final : public mapping::PlaceSegmenterInterface {
 public:
  explicit RecordingSegmenter(std::vector<std::string>* inputs)
      : real_(mapping::CreatePlaceSegmenter({})), inputs_(inputs) {}
  std::vector<core::PlaceChange> AddKeyframe(const core::Keyframe& k) override {
    inputs_->push_back("keyframe " + k.robot_id + "/" + std::to_string(k.keyframe_id));
    return real_->AddKeyframe(k);
  }
  std::vector<core::PlaceChange> AddDetections(const core::DetectionSet& d) override {
    inputs_->push_back("detections " + d.robot_id + "/" + std::to_string(d.keyframe_id));
    return real_->AddDetections(d);
  }
  std::vector<core::PlaceChange> AddScan(const core::Scan& s) override {
    inputs_->push_back("scan " + s.robot_id + "#" + std::to_string(s.scan_id) + "@" + std::to_string(s.keyframe_id));
    return real_->AddScan(s);
  }
  std::vector<core::PlaceChange> AddLoopClosure(const core::LoopClosure& c) override {
    inputs_->push_back("loop closure " + c.robot_id + "/" + std::to_string(c.keyframe_id));
    return real_->AddLoopClosure(c);
  }
  std::vector<core::PlaceChange> Flush() override {
    inputs_->push_back("flush");
    return real_->Flush();
  }
  const std::map<uint64_t, core::Place>& places() const override { return real_->places(); }
  const std::map<uint64_t, core::PlaceEdge>& edges() const override { return real_->edges(); }
  std::optional<uint64_t> PlaceOf(const core::KeyframeRef& k) const override { return real_->PlaceOf(k); }

 private:
  std::unique_ptr<mapping::PlaceSegmenterInterface> real_;
  std::vector<std::string>* inputs_;
};

// A 360-beam scan in a round room 3 m across.
core::Scan ScanAt(const std::string& robot_id, uint64_t scan_id, uint64_t keyframe_id, const core::Pose& pose) {
  core::Scan scan;
  scan.map_id = "floor";
  scan.robot_id = robot_id;
  scan.scan_id = scan_id;
  scan.keyframe_id = keyframe_id;
  scan.pose = pose;
  scan.angle_min_rad = -3.14159f;
  scan.angle_increment_rad = 2.f * 3.14159f / 360.f;
  scan.range_max_m = 10.f;
  scan.ranges_m.assign(360, 3.f);
  scan.qualities.assign(360, 1.f);
  return scan;
}

// Keyframe `id` of robot r2, walking 0.5 m per keyframe and seeing four landmarks.
core::Keyframe StepOfRobotTwo(uint64_t id) {
  core::Keyframe k;
  k.map_id = "floor";
  k.robot_id = "r2";
  k.keyframe_id = id;
  k.pose = core::Pose::Planar(0.5 * static_cast<double>(id), 0.0, 0.0);
  k.landmark_ids = {1, 2, 3, 4};
  return k;
}

std::vector<std::string> WithoutFlushes(std::vector<std::string> inputs) {
  inputs.erase(std::remove(inputs.begin(), inputs.end(), "flush"), inputs.end());
  return inputs;
}

class MappingWorkerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("mapping-worker-" + std::to_string(::getpid()) + ".db")).string();
    std::filesystem::remove(path_);
    storage::MapStoreOptions so;
    so.path = path_;
    auto store = storage::CreateSqliteMapStore(so);
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    store_ = std::move(store).value();
    worker_ = std::make_unique<MappingWorker>("floor", std::make_unique<RecordingSegmenter>(&inputs_), store_.get(),
                                              [this](core::MapEvent e) {
                                                std::lock_guard<std::mutex> lock(mutex_);
                                                events_.push_back(std::move(e));
                                              });
    IngestOptions options;
    options.ack_min_interval_ns = 0;
    pipeline_ = std::make_unique<IngestPipeline>(
        options, store_.get(), [](const core::Reject&) {}, [](const core::Ack&) {},
        [this] { return now_ns_ += 1'000'000; },
        [this](const std::string&, MappingSample sample) { worker_->Submit(std::move(sample)); });
    store_->SetCommitCallback([this](const storage::CommittedBatch& b) { pipeline_->OnCommitted(b); });
    ASSERT_TRUE(pipeline_->Start().ok());
    ASSERT_TRUE(pipeline_->CreateMap("floor").ok());
    ASSERT_TRUE(worker_->Rebuild().ok());
    worker_->Start();
  }
  void TearDown() override {
    worker_->Stop();
    store_->Close();
    pipeline_.reset();
    worker_.reset();
    store_.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }

  // A robot walking 4 m through one room whose walls it sees all round, its camera seeing
  // `objects` from every keyframe; with `scans`, its laser scan follows each keyframe (scan id
  // 10 + keyframe id).
  void WalkThroughRoom(const std::vector<const char*>& objects, bool scans = false) {
    for (uint64_t id = 1; id <= 9; ++id) {
      const core::Pose pose = core::Pose::Planar(0.5 * static_cast<double>(id), 0.0, 0.0);
      Step(id, pose, objects, scans ? std::optional(ScanAt("r1", 10 + id, id, pose)) : std::nullopt);
    }
    ASSERT_TRUE(store_->Flush().ok());
    worker_->WaitIdle();
  }

  // Keyframe `id` of r1 at `pose`, seeing landmarks 1..40; then its scan, if any, and the
  // detections of `objects` (none: decided without waiting).
  void Step(uint64_t id, const core::Pose& pose, const std::vector<const char*>& objects,
            const std::optional<core::Scan>& scan) {
    core::Keyframe k;
    k.map_id = "floor";
    k.robot_id = "r1";
    k.keyframe_id = id;
    k.stamp_ns = static_cast<int64_t>(id) * 500'000'000;
    k.pose = pose;
    for (uint64_t l = 1; l <= 40; ++l) k.landmark_ids.push_back(l);
    pipeline_->OnKeyframe(k);
    if (scan) pipeline_->OnScan(*scan);
    core::DetectionSet d;
    d.map_id = "floor";
    d.robot_id = "r1";
    d.keyframe_id = id;
    d.stamp_ns = k.stamp_ns;
    for (const char* name : objects) d.detections.push_back({*core::CocoClassId(name), 0.9f});
    pipeline_->OnDetections(d);
  }

  std::string path_;
  std::unique_ptr<storage::MapStoreInterface> store_;
  std::unique_ptr<MappingWorker> worker_;
  std::unique_ptr<IngestPipeline> pipeline_;
  std::mutex mutex_;
  std::vector<core::MapEvent> events_;
  std::vector<std::string> inputs_;  // what worker_'s segmenter took (worker thread; read when idle)
  int64_t now_ns_ = 0;
};

TEST_F(MappingWorkerTest, AStoredPlaceCarriesItsObjectsAndItsCategoryGuess) {
  WalkThroughRoom({"refrigerator", "microwave", "cup"});
  auto places = store_->ListPlaces("floor");
  ASSERT_TRUE(places.ok()) << places.status().ToString();
  ASSERT_EQ(places->size(), 1u);
  const core::PlaceInfo& p = places->front();
  EXPECT_EQ(p.keyframes, 9u);
  EXPECT_EQ(p.category, "kitchen");
  EXPECT_EQ(p.objects.size(), 3u);
  std::lock_guard<std::mutex> lock(mutex_);
  ASSERT_FALSE(events_.empty()) << "a stored place is announced";
  EXPECT_EQ(events_.front().entity_id, p.place_id);
}

// A classifier saying "lab" (default list index 4) most of the time names the place, over the
// kitchen its objects suggest; the restarted worker, replaying the log, gives the same label.
TEST_F(MappingWorkerTest, ClassifierVectorsNameThePlaceAndARebuildKeepsTheLabel) {
  for (uint64_t id = 1; id <= 9; ++id) {
    std::vector<float> v(8, 0.05f);
    v[id % 3 == 0 ? 1 : 4] = 0.65f;  // every third frame says corridor
    pipeline_->OnCategoryVector({"floor", "r1", id, static_cast<int64_t>(id) * 500'000'000, v});  // held for its keyframe
  }
  WalkThroughRoom({"refrigerator", "microwave", "cup"});
  auto places = store_->ListPlaces("floor");
  ASSERT_TRUE(places.ok() && places->size() == 1u);
  EXPECT_EQ(places->front().category, "lab");
  EXPECT_EQ(places->front().category_vectors, 9u);
  EXPECT_GT(places->front().category_probability, 0.5f);
  const auto vectors_logged = [&] {
    auto log = store_->LoadMappingLog("floor");
    return log.ok() ? std::count_if(log->begin(), log->end(), [](const storage::MappingLogEntry& e) {
      return e.kind == storage::MappingLogEntry::Kind::kCategoryVector;
    }) : -1;
  };
  EXPECT_EQ(vectors_logged(), 9);
  // A replayed vector (a robot restarted) is not taken or logged again.
  pipeline_->OnCategoryVector({"floor", "r1", 2, 1'000'000'000, std::vector<float>(8, 0.125f)});
  ASSERT_TRUE(store_->Flush().ok());
  worker_->WaitIdle();
  EXPECT_EQ(vectors_logged(), 9);

  worker_->Stop();
  std::vector<std::string> inputs;
  MappingWorker restarted("floor", std::make_unique<RecordingSegmenter>(&inputs), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(restarted.Rebuild().ok());
  auto rebuilt = store_->ListPlaces("floor");
  ASSERT_TRUE(rebuilt.ok() && rebuilt->size() == 1u);
  EXPECT_EQ(rebuilt->front().category, "lab");
  EXPECT_EQ(rebuilt->front().category_vectors, 9u);
  EXPECT_FLOAT_EQ(rebuilt->front().category_probability, places->front().category_probability);
}

TEST_F(MappingWorkerTest, ARoomLookedIntoByOneDoorIsStoredAsAPlaceOfItsOwn) {
  // r1 walks through a 0.9 m door at x = 2.75 and back out by it, seeing the same landmarks on
  // both sides: only the scans tell the room beyond apart.
  const auto walls = mapping::st360::testing::WallWithDoor(2.75, 0.9);
  for (uint64_t i = 0; i < 20; ++i) {
    const bool back = i >= 10;
    const double x = 0.5 * static_cast<double>(back ? 19 - i : i), yaw = back ? std::numbers::pi : 0.0;
    core::Scan scan = mapping::st360::testing::RaycastScan("r1", i + 1, x, 0.0, yaw, walls);
    scan.map_id = "floor";
    scan.scan_id = 100 + i;
    scan.qualities.assign(scan.ranges_m.size(), 1.f);
    Step(i + 1, core::Pose::Planar(x, 0.0, yaw), {}, scan);
  }
  ASSERT_TRUE(store_->Flush().ok());
  worker_->WaitIdle();

  auto places = store_->ListPlaces("floor");
  ASSERT_TRUE(places.ok()) << places.status().ToString();
  ASSERT_EQ(places->size(), 2u) << "the place outside and the room";
  auto rows = store_->ListKeyframePlaces("floor", 0, 100);
  ASSERT_TRUE(rows.ok()) << rows.status().ToString();
  std::map<uint64_t, uint64_t> place_of;
  for (const storage::KeyframePlace& r : *rows) place_of[r.keyframe.keyframe_id] = r.place_id;
  ASSERT_EQ(place_of.size(), 20u);
  EXPECT_NE(place_of[8], place_of[1]) << "stored beyond the door";
  EXPECT_EQ(place_of[20], place_of[1]) << "back out";
  std::lock_guard<std::mutex> lock(mutex_);
  EXPECT_TRUE(std::any_of(events_.begin(), events_.end(), [&](const core::MapEvent& e) {
    return e.entity == core::EntityKind::kPlace && e.entity_id == place_of[8] && e.kind == core::EventKind::kCreated;
  })) << "the room is announced";
}

TEST_F(MappingWorkerTest, ARebuildReplaysTheMappingLogToTheSamePlaces) {
  WalkThroughRoom({"toilet", "sink"}, /*scans=*/true);
  worker_->Stop();
  auto before = store_->ListPlaces("floor");
  ASSERT_TRUE(before.ok());
  auto log = store_->LoadMappingLog("floor");
  ASSERT_TRUE(log.ok());
  // Nine keyframes, their scans and detections, each logged once, and the flushes between steps.
  for (auto kind : {storage::MappingLogEntry::Kind::kKeyframe, storage::MappingLogEntry::Kind::kScan,
                    storage::MappingLogEntry::Kind::kDetections}) {
    EXPECT_EQ(std::count_if(log->begin(), log->end(), [&](const auto& e) { return e.kind == kind; }), 9);
  }

  std::vector<std::string> replayed;
  MappingWorker restarted("floor", std::make_unique<RecordingSegmenter>(&replayed), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(restarted.Rebuild().ok());
  EXPECT_EQ(replayed, inputs_) << "the same inputs in the same order, flushes where they were";
  auto after = store_->ListPlaces("floor");
  ASSERT_TRUE(after.ok());
  ASSERT_EQ(after->size(), before->size());
  for (size_t i = 0; i < after->size(); ++i) {
    EXPECT_EQ((*after)[i].place_id, (*before)[i].place_id);
    EXPECT_EQ((*after)[i].keyframes, (*before)[i].keyframes);
    EXPECT_EQ((*after)[i].category, "washroom");
  }
  auto replayed_log = store_->LoadMappingLog("floor");
  ASSERT_TRUE(replayed_log.ok());
  EXPECT_EQ(replayed_log->size(), log->size()) << "a log that ends in a flush needs nothing more";
}

TEST_F(MappingWorkerTest, KeyframesStoredWithoutTheLogAreMappedAndLoggedByTheRebuild) {
  worker_->Stop();
  // Keyframes the segmenter never took (a store from before the log, or a crash before mapping).
  for (uint64_t id = 1; id <= 4; ++id) ASSERT_TRUE(store_->EnqueueKeyframe(StepOfRobotTwo(id)).ok());
  ASSERT_TRUE(store_->Flush().ok());
  MappingWorker restarted("floor", mapping::CreatePlaceSegmenter({}), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(restarted.Rebuild().ok());
  auto places = store_->ListPlaces("floor");
  ASSERT_TRUE(places.ok());
  ASSERT_EQ(places->size(), 1u);
  EXPECT_EQ(places->front().keyframes, 4u);
  auto log = store_->LoadMappingLog("floor");
  ASSERT_TRUE(log.ok());
  ASSERT_EQ(log->size(), 5u) << "four keyframes and a flush";
  EXPECT_EQ(log->back().kind, storage::MappingLogEntry::Kind::kFlush);
}

TEST_F(MappingWorkerTest, KeyframeScansReachTheSegmenterInTheRunsOrderAndAreLogged) {
  pipeline_->OnScan(ScanAt("r1", 5, 0, core::Pose::Planar(0, 0, 0)));  // of no keyframe: no use to it
  WalkThroughRoom({"bed"}, /*scans=*/true);
  std::vector<std::string> expected;
  for (int id = 1; id <= 9; ++id) {
    const std::string k = std::to_string(id);
    // Each keyframe, then its detections, then its scans (README "The map of a run"), whatever
    // order they came in.
    expected.insert(expected.end(),
                    {"keyframe r1/" + k, "detections r1/" + k, "scan r1#" + std::to_string(10 + id) + "@" + k});
  }
  EXPECT_EQ(WithoutFlushes(inputs_), expected);
  auto log = store_->LoadMappingLog("floor");
  ASSERT_TRUE(log.ok()) << log.status().ToString();
  std::vector<storage::MappingLogEntry> scans;
  std::copy_if(log->begin(), log->end(), std::back_inserter(scans),
               [](const auto& e) { return e.kind == storage::MappingLogEntry::Kind::kScan; });
  ASSERT_EQ(scans.size(), 9u);
  EXPECT_EQ(scans.front(), (storage::MappingLogEntry{storage::MappingLogEntry::Kind::kScan, {"r1", 1}, {}, 11}));
  EXPECT_EQ(scans.back(), (storage::MappingLogEntry{storage::MappingLogEntry::Kind::kScan, {"r1", 9}, {}, 19}));
}

TEST_F(MappingWorkerTest, ScansStoredWithoutTheLogAreMappedAfterTheirKeyframesByTheRebuild) {
  worker_->Stop();
  // What the store took while the segmenter did not (a crash before mapping): a scan of a
  // keyframe never stored first, then keyframes each followed by its scan.
  ASSERT_TRUE(store_->EnqueueScan(ScanAt("r2", 1, 7, core::Pose::Planar(0, 0, 0))).ok());
  for (uint64_t id = 1; id <= 2; ++id) {
    const core::Keyframe k = StepOfRobotTwo(id);
    ASSERT_TRUE(store_->EnqueueKeyframe(k).ok());
    ASSERT_TRUE(store_->EnqueueScan(ScanAt("r2", 1 + id, id, k.pose)).ok());
  }
  ASSERT_TRUE(store_->Flush().ok());
  std::vector<std::string> fed;
  MappingWorker restarted("floor", std::make_unique<RecordingSegmenter>(&fed), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(restarted.Rebuild().ok());
  EXPECT_EQ(fed, (std::vector<std::string>{"keyframe r2/1", "scan r2#2@1", "keyframe r2/2", "scan r2#3@2",
                                           "scan r2#1@7", "flush"}));
  using Entry = storage::MappingLogEntry;
  auto log = store_->LoadMappingLog("floor");
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(*log, (std::vector<Entry>{{Entry::Kind::kKeyframe, {"r2", 1}, {}},
                                      {Entry::Kind::kScan, {"r2", 1}, {}, 2},
                                      {Entry::Kind::kKeyframe, {"r2", 2}, {}},
                                      {Entry::Kind::kScan, {"r2", 2}, {}, 3},
                                      {Entry::Kind::kScan, {"r2", 7}, {}, 1},
                                      {Entry::Kind::kFlush, {}, {}}}));
  // Logged now, so a second restart replays them rather than mapping them again.
  std::vector<std::string> again;
  MappingWorker second("floor", std::make_unique<RecordingSegmenter>(&again), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(second.Rebuild().ok());
  EXPECT_EQ(again, fed);
  EXPECT_EQ(store_->LoadMappingLog("floor")->size(), log->size());
}

TEST_F(MappingWorkerTest, DetectionsAndClosuresStoredWithoutTheLogFollowTheirKeyframesByTheRebuild) {
  worker_->Stop();
  using Entry = storage::MappingLogEntry;
  // r2/1 was mapped before a crash; its detections, r2/2 with its own, and a loop closure between
  // them were stored but never mapped.
  for (uint64_t id = 1; id <= 2; ++id) ASSERT_TRUE(store_->EnqueueKeyframe(StepOfRobotTwo(id)).ok());
  ASSERT_TRUE(store_->EnqueueLoopClosure(core::LoopClosure{"floor", "r2", 2, "r2", 1, {}, 0.9f}).ok());
  for (uint64_t id : {2, 1}) {
    ASSERT_TRUE(store_->EnqueueDetections(core::DetectionSet{"floor", "r2", id, 0, {{}}}).ok());
  }
  storage::PlaceGraphUpdate logged;
  logged.map_id = "floor";
  logged.log = {{Entry::Kind::kKeyframe, {"r2", 1}, {}}, {Entry::Kind::kFlush, {}, {}}};
  ASSERT_TRUE(store_->EnqueuePlaceGraphUpdate(logged).ok());
  ASSERT_TRUE(store_->Flush().ok());
  std::vector<std::string> fed;
  MappingWorker restarted("floor", std::make_unique<RecordingSegmenter>(&fed), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(restarted.Rebuild().ok());
  EXPECT_EQ(fed, (std::vector<std::string>{"keyframe r2/1", "flush", "detections r2/1", "keyframe r2/2",
                                           "detections r2/2", "loop closure r2/2", "flush"}));
  auto log = store_->LoadMappingLog("floor");
  ASSERT_TRUE(log.ok());
  EXPECT_EQ(std::vector<Entry>(log->begin() + 2, log->end()),
            (std::vector<Entry>{{Entry::Kind::kDetections, {"r2", 1}, {}},
                                {Entry::Kind::kKeyframe, {"r2", 2}, {}},
                                {Entry::Kind::kDetections, {"r2", 2}, {}},
                                {Entry::Kind::kLoopClosure, {"r2", 2}, {"r2", 1}},
                                {Entry::Kind::kFlush, {}, {}}}))
      << "logged now, after what was logged before";
}

TEST_F(MappingWorkerTest, ARebuildPutsBackEveryKeyframePlaceTheFileHasWrongAndRetiresGhostPlaces) {
  WalkThroughRoom({"bed"});
  worker_->Stop();
  auto places = store_->ListPlaces("floor");
  auto keyframes = store_->TailKeyframes("floor", "r1", 100);
  ASSERT_TRUE(places.ok() && keyframes.ok());
  ASSERT_EQ(keyframes->size(), 9u);
  // A file that disagrees with its log (an older segmenter wrote it): a place no replay makes,
  // holding keyframe 3, and keyframe 4 with no place.
  storage::PlaceGraphUpdate stale;
  stale.map_id = "floor";
  core::Place ghost;
  ghost.id = 99;
  stale.places = {storage::StoredPlace::Of(ghost)};
  stale.keyframe_places = {{{"r1", 3}, 99}, {{"r1", 4}, 0}};
  ASSERT_TRUE(store_->EnqueuePlaceGraphUpdate(stale).ok());
  ASSERT_TRUE(store_->Flush().ok());
  ASSERT_EQ(store_->TailKeyframes("floor", "r1", 100)->at(3).place_id, 0u);

  std::vector<core::MapEvent> events;
  MappingWorker restarted("floor", mapping::CreatePlaceSegmenter({}), store_.get(),
                          [&](core::MapEvent e) { events.push_back(std::move(e)); });
  ASSERT_TRUE(restarted.Rebuild().ok());
  auto rebuilt_places = store_->ListPlaces("floor");
  auto rebuilt_keyframes = store_->TailKeyframes("floor", "r1", 100);
  ASSERT_TRUE(rebuilt_places.ok() && rebuilt_keyframes.ok());
  // Clients may have been told of place 99: it stays, merged into the place now holding keyframe 3.
  ASSERT_EQ(rebuilt_places->size(), places->size() + 1);
  const core::PlaceInfo& retired = rebuilt_places->back();
  EXPECT_EQ(retired.place_id, 99u);
  EXPECT_EQ(retired.merged_into_id, (*keyframes)[2].place_id);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events[0].entity_id, 99u);
  EXPECT_EQ(events[0].kind, core::EventKind::kMerged);
  EXPECT_EQ(events[0].merged_into_id, (*keyframes)[2].place_id);
  for (size_t i = 0; i < places->size(); ++i) {
    EXPECT_EQ((*rebuilt_places)[i].place_id, (*places)[i].place_id);
    EXPECT_EQ((*rebuilt_places)[i].keyframes, (*places)[i].keyframes);
  }
  for (size_t i = 0; i < keyframes->size(); ++i) {
    EXPECT_EQ((*rebuilt_keyframes)[i].place_id, (*keyframes)[i].place_id) << "keyframe " << i + 1;
  }
}

TEST_F(MappingWorkerTest, ARebuildWithMoreRowsToRewriteThanItKeepsReadsThemAgainAndPutsEveryOneBack) {
  WalkThroughRoom({"bed"});
  worker_->Stop();
  auto keyframes = store_->TailKeyframes("floor", "r1", 100);
  ASSERT_TRUE(keyframes.ok());
  ASSERT_EQ(keyframes->size(), 9u);
  // Five rows lose their place, as in a file stored before its mapping log.
  storage::PlaceGraphUpdate stale;
  stale.map_id = "floor";
  for (uint64_t id = 2; id <= 6; ++id) stale.keyframe_places.push_back({{"r1", id}, 0});
  ASSERT_TRUE(store_->EnqueuePlaceGraphUpdate(stale).ok());
  ASSERT_TRUE(store_->Flush().ok());

  // It keeps one row to rewrite and reads two at a time: past the first, it reads the file again.
  RebuildOptions small;
  small.page_rows = 2;
  small.max_rewrites_kept = 1;
  MappingWorker restarted("floor", mapping::CreatePlaceSegmenter({}), store_.get(), [](core::MapEvent) {}, small);
  ASSERT_TRUE(restarted.Rebuild().ok());
  auto rebuilt = store_->TailKeyframes("floor", "r1", 100);
  ASSERT_TRUE(rebuilt.ok());
  ASSERT_EQ(rebuilt->size(), keyframes->size());
  for (size_t i = 0; i < keyframes->size(); ++i) {
    EXPECT_NE((*rebuilt)[i].place_id, 0u) << "keyframe " << i + 1;
    EXPECT_EQ((*rebuilt)[i].place_id, (*keyframes)[i].place_id) << "keyframe " << i + 1;
  }
}

TEST(RebuildOptions, ValidateNamesTheBrokenRule) {
  EXPECT_TRUE(RebuildOptions{}.Validate().ok());
  RebuildOptions none;
  none.page_rows = 0;
  EXPECT_EQ(none.Validate().message(), "RebuildOptions.page_rows must be >= 1");
}

TEST_F(MappingWorkerTest, ARebuildSkipsALoggedScanTheStoreLacks) {
  worker_->Stop();
  using Entry = storage::MappingLogEntry;
  ASSERT_TRUE(store_->EnqueueKeyframe(StepOfRobotTwo(1)).ok());
  // The log names scan 5 of keyframe r2/1, which the store never took.
  storage::PlaceGraphUpdate logged;
  logged.map_id = "floor";
  logged.log = {{Entry::Kind::kKeyframe, {"r2", 1}, {}},
                {Entry::Kind::kScan, {"r2", 1}, {}, 5},
                {Entry::Kind::kFlush, {}, {}}};
  ASSERT_TRUE(store_->EnqueuePlaceGraphUpdate(logged).ok());
  ASSERT_TRUE(store_->Flush().ok());
  std::vector<std::string> fed;
  MappingWorker restarted("floor", std::make_unique<RecordingSegmenter>(&fed), store_.get(), [](core::MapEvent) {});
  Status rebuilt = restarted.Rebuild();
  ASSERT_TRUE(rebuilt.ok()) << rebuilt.ToString();
  EXPECT_EQ(fed, (std::vector<std::string>{"keyframe r2/1", "flush"}));
  EXPECT_EQ(store_->LoadMappingLog("floor")->size(), 3u) << "nothing is left to map or log";
}

// Many scans stored without the log (a crash before mapping): the first rebuild maps every one
// after its keyframe and logs it, the second replays that log, each fed the same scans. Each
// rebuild's time is printed (scans are loaded one at a time as the segmenter takes them).
TEST_F(MappingWorkerTest, ARebuildFeedsEveryOneOfManyStoredScansAndItsReplayFeedsThemAgain) {
  worker_->Stop();
  constexpr uint64_t kScans = 20000;
  for (uint64_t id = 1; id <= kScans; ++id) {
    const core::Keyframe k = StepOfRobotTwo(id);
    ASSERT_TRUE(store_->EnqueueKeyframe(k).ok());
    ASSERT_TRUE(store_->EnqueueScan(ScanAt("r2", id, id, k.pose)).ok());
    if (id % 500 == 0) {
      ASSERT_TRUE(store_->Flush().ok());  // bounds the store's queue
    }
  }
  ASSERT_TRUE(store_->Flush().ok());
  const auto scans_fed = [](const std::vector<std::string>& inputs) {
    return std::count_if(inputs.begin(), inputs.end(), [](const std::string& s) { return s.rfind("scan ", 0) == 0; });
  };
  std::vector<std::string> fed;
  MappingWorker first("floor", std::make_unique<RecordingSegmenter>(&fed), store_.get(), [](core::MapEvent) {});
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(first.Rebuild().ok());
  const auto t1 = std::chrono::steady_clock::now();
  EXPECT_EQ(scans_fed(fed), static_cast<std::ptrdiff_t>(kScans));
  std::vector<std::string> again;
  MappingWorker second("floor", std::make_unique<RecordingSegmenter>(&again), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(second.Rebuild().ok());
  const auto t2 = std::chrono::steady_clock::now();
  EXPECT_EQ(again, fed);
  std::cout << "rebuild of " << kScans << " unlogged scans " << std::chrono::duration<double>(t1 - t0).count()
            << " s, replay of their log " << std::chrono::duration<double>(t2 - t1).count() << " s\n";
}

}  // namespace
}  // namespace placegraph::ingest
