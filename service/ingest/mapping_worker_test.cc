// The mapping worker on a real SQLite file, fed by the real ingest pipeline as in the daemon.
#include "service/ingest/mapping_worker.h"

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

}  // namespace
}  // namespace placegraph::ingest
