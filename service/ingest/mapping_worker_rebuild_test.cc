// The mapping worker's rebuild on a real SQLite file: the mapping log replayed, inputs stored
// without the log mapped, keyframe places put back.
#include "service/ingest/mapping_worker_test_fixture.h"

namespace placegraph::ingest::testing {
namespace {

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
}  // namespace placegraph::ingest::testing
