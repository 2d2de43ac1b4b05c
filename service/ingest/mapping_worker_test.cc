// The mapping worker on a real SQLite file, fed by the real ingest pipeline as in the daemon: the
// live half (places, categories, scans in the run's order).
#include "service/ingest/mapping_worker_test_fixture.h"

namespace placegraph::ingest::testing {
namespace {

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

}  // namespace
}  // namespace placegraph::ingest::testing
