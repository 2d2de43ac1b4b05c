// The mapping worker on a real SQLite file, fed by the real ingest pipeline as in the daemon.
#include "service/ingest/mapping_worker.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include "service/core/coco_classes.h"
#include "service/ingest/ingest_pipeline.h"
#include "service/mapping/place_segmenter_factory.h"
#include "storage/map_store_interface.h"

namespace placegraph::ingest {
namespace {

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
    worker_ = std::make_unique<MappingWorker>("floor", mapping::CreatePlaceSegmenter({}), store_.get(),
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
  // `objects` from every keyframe.
  void WalkThroughRoom(const std::vector<const char*>& objects) {
    for (uint64_t id = 1; id <= 9; ++id) {
      core::Keyframe k;
      k.map_id = "floor";
      k.robot_id = "r1";
      k.keyframe_id = id;
      k.stamp_ns = static_cast<int64_t>(id) * 500'000'000;
      k.pose = core::Pose::Planar(0.5 * static_cast<double>(id), 0.0, 0.0);
      for (uint64_t l = 1; l <= 40; ++l) k.landmark_ids.push_back(l);
      pipeline_->OnKeyframe(k);
      core::DetectionSet d;
      d.map_id = "floor";
      d.robot_id = "r1";
      d.keyframe_id = id;
      d.stamp_ns = k.stamp_ns;
      for (const char* name : objects) d.detections.push_back({*core::CocoClassId(name), 0.9f});
      pipeline_->OnDetections(d);
    }
    ASSERT_TRUE(store_->Flush().ok());
    worker_->WaitIdle();
  }

  std::string path_;
  std::unique_ptr<storage::MapStoreInterface> store_;
  std::unique_ptr<MappingWorker> worker_;
  std::unique_ptr<IngestPipeline> pipeline_;
  std::mutex mutex_;
  std::vector<core::MapEvent> events_;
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

TEST_F(MappingWorkerTest, ARebuildReplaysTheMappingLogToTheSamePlaces) {
  WalkThroughRoom({"toilet", "sink"});
  worker_->Stop();
  auto before = store_->ListPlaces("floor");
  ASSERT_TRUE(before.ok());
  auto log = store_->LoadMappingLog("floor");
  ASSERT_TRUE(log.ok());
  // Nine keyframes and their detections, each logged once, and the flushes between steps.
  EXPECT_EQ(std::count_if(log->begin(), log->end(),
                          [](const auto& e) { return e.kind == storage::MappingLogEntry::Kind::kKeyframe; }),
            9);
  EXPECT_EQ(std::count_if(log->begin(), log->end(),
                          [](const auto& e) { return e.kind == storage::MappingLogEntry::Kind::kDetections; }),
            9);

  MappingWorker restarted("floor", mapping::CreatePlaceSegmenter({}), store_.get(), [](core::MapEvent) {});
  ASSERT_TRUE(restarted.Rebuild().ok());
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
  for (uint64_t id = 1; id <= 4; ++id) {
    core::Keyframe k;
    k.map_id = "floor";
    k.robot_id = "r2";
    k.keyframe_id = id;
    k.pose = core::Pose::Planar(0.5 * static_cast<double>(id), 0.0, 0.0);
    k.landmark_ids = {1, 2, 3, 4};
    ASSERT_TRUE(store_->EnqueueKeyframe(k).ok());
  }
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

}  // namespace
}  // namespace placegraph::ingest
