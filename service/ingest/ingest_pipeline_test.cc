#include "service/ingest/ingest_pipeline.h"

#include <filesystem>
#include <mutex>
#include <vector>

#include <gtest/gtest.h>

#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::ingest {
namespace {

core::Keyframe Kf(const std::string& map, const std::string& robot, uint64_t id) {
  core::Keyframe k;
  k.map_id = map;
  k.robot_id = robot;
  k.keyframe_id = id;
  k.pose = core::Pose::Planar(static_cast<double>(id), 0, 0);
  k.landmark_ids = {id, id + 1};
  return k;
}

// The real pipeline on a real SQLite file; acks and rejects are collected as a robot sees them.
class IngestPipelineTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("ingest-" + std::to_string(::getpid()) + "-" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db"))
                .string();
    std::filesystem::remove(path_);
    Open(false);
    ASSERT_TRUE(pipeline_->CreateMap("floor").ok());
  }
  void TearDown() override {
    Close();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }
  void Open(bool auto_create) {
    storage::MapStoreOptions so;
    so.path = path_;
    auto store = storage::CreateSqliteMapStore(so);
    ASSERT_TRUE(store.ok()) << store.status().ToString();
    store_ = std::move(store).value();
    IngestOptions options;
    options.auto_create_maps = auto_create;
    options.ack_min_interval_ns = 0;
    pipeline_ = std::make_unique<IngestPipeline>(
        options, store_.get(),
        [this](const core::Reject& r) {
          std::lock_guard<std::mutex> lock(mutex_);
          rejects_.push_back(r);
        },
        [this](const core::Ack& a) {
          std::lock_guard<std::mutex> lock(mutex_);
          acks_.push_back(a);
        },
        [this] { return now_ns_ += 1'000'000; });
    store_->SetCommitCallback([this](const storage::CommittedBatch& b) { pipeline_->OnCommitted(b); });
    ASSERT_TRUE(pipeline_->Start().ok());
  }
  void Close() {
    if (store_) store_->Close();
    pipeline_.reset();
    store_.reset();
  }
  void Commit() { ASSERT_TRUE(store_->Flush().ok()); }
  std::vector<core::Reject> Rejects() {
    std::lock_guard<std::mutex> lock(mutex_);
    return rejects_;
  }
  uint64_t LastAck(const std::string& robot) {
    std::lock_guard<std::mutex> lock(mutex_);
    uint64_t last = 0;
    for (const auto& a : acks_) if (a.robot_id == robot) last = a.last_keyframe_id;
    return last;
  }
  size_t AckCount() {
    std::lock_guard<std::mutex> lock(mutex_);
    return acks_.size();
  }

  std::string path_;
  std::unique_ptr<storage::MapStoreInterface> store_;
  std::unique_ptr<IngestPipeline> pipeline_;
  std::mutex mutex_;
  std::vector<core::Reject> rejects_;
  std::vector<core::Ack> acks_;
  int64_t now_ns_ = 0;
};

TEST_F(IngestPipelineTest, CommittedKeyframesAreAcknowledgedWithTheHighestId) {
  for (uint64_t id = 1; id <= 5; ++id) pipeline_->OnKeyframe(Kf("floor", "r1", id));
  Commit();
  EXPECT_EQ(LastAck("r1"), 5u);
  EXPECT_TRUE(Rejects().empty());
}

TEST_F(IngestPipelineTest, RepeatOfCommittedIdIsAcknowledgedAgainAndStoredOnce) {
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  pipeline_->OnKeyframe(Kf("floor", "r1", 2));
  Commit();
  const size_t acks_before = AckCount();
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  Commit();
  EXPECT_GT(AckCount(), acks_before);
  EXPECT_EQ(LastAck("r1"), 2u);
  EXPECT_TRUE(Rejects().empty());
  auto stored = store_->LoadKeyframes("floor");
  ASSERT_TRUE(stored.ok());
  EXPECT_EQ(stored->size(), 2u);
}

TEST_F(IngestPipelineTest, LowerIdNeverStoredIsRejectedAsRegression) {
  pipeline_->OnKeyframe(Kf("floor", "r1", 10));
  Commit();
  pipeline_->OnKeyframe(Kf("floor", "r1", 5));
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kKeyframeIdRegression);
  EXPECT_EQ(Rejects()[0].sample_id, 5u);
  auto stored = store_->LoadKeyframes("floor");
  ASSERT_TRUE(stored.ok());
  EXPECT_EQ(stored->size(), 1u);
}

TEST_F(IngestPipelineTest, UnknownMapIsRejectedAndNothingStored) {
  pipeline_->OnKeyframe(Kf("elsewhere", "r1", 1));
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kUnknownMap);
  auto maps = store_->ListMaps();
  ASSERT_TRUE(maps.ok());
  EXPECT_EQ(maps->size(), 1u);
}

TEST_F(IngestPipelineTest, AutoCreateMapsCreatesTheMapOnItsFirstKeyframe) {
  Close();
  Open(true);
  pipeline_->OnKeyframe(Kf("elsewhere", "r1", 1));
  Commit();
  EXPECT_TRUE(Rejects().empty());
  EXPECT_EQ(LastAck("r1"), 1u);
}

TEST_F(IngestPipelineTest, DetectionsBeforeTheirKeyframeAreHeldThenStored) {
  core::DetectionSet d;
  d.map_id = "floor";
  d.robot_id = "r1";
  d.keyframe_id = 1;
  d.detections.resize(2);
  d.detections[0].confidence = d.detections[1].confidence = 0.9f;
  pipeline_->OnDetections(d);
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  Commit();
  EXPECT_TRUE(Rejects().empty());
  auto tail = store_->TailKeyframes("floor", "r1", 10);
  ASSERT_TRUE(tail.ok());
  ASSERT_EQ(tail->size(), 1u);
  EXPECT_EQ((*tail)[0].detections, 2u);
}

TEST_F(IngestPipelineTest, DetectionsOfAKeyframeThatNeverCameAreRejected) {
  core::DetectionSet d;
  d.map_id = "floor";
  d.robot_id = "r1";
  d.keyframe_id = 1;
  pipeline_->OnDetections(d);
  pipeline_->OnKeyframe(Kf("floor", "r1", 2));  // the robot moved on without keyframe 1
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kUnknownKeyframe);
}

TEST_F(IngestPipelineTest, RestartKnowsCommittedProgress) {
  pipeline_->OnKeyframe(Kf("floor", "r1", 3));
  Commit();
  Close();
  Open(false);
  pipeline_->OnKeyframe(Kf("floor", "r1", 3));  // replayed from the robot's history
  pipeline_->OnKeyframe(Kf("floor", "r1", 2));  // never stored
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].sample_id, 2u);
  EXPECT_EQ(LastAck("r1"), 3u);
}

TEST_F(IngestPipelineTest, StatusCountsRejectsByReasonPerRobot) {
  core::Keyframe bad = Kf("floor", "r2", 1);
  bad.pose.rotation = Eigen::Quaterniond(2, 0, 0, 0);
  pipeline_->OnKeyframe(bad);
  pipeline_->OnKeyframe(bad);
  pipeline_->OnKeyframe(Kf("floor", "r2", 2));
  Commit();
  core::MapQueryReply status = pipeline_->StatusReply();
  EXPECT_EQ(status.rejects_total, 2u);
  EXPECT_EQ(status.keyframes_total, 1u);
  ASSERT_EQ(status.reject_counts.size(), 1u);
  EXPECT_EQ(status.reject_counts[0].robot_id, "r2");
  EXPECT_EQ(status.reject_counts[0].reason, core::RejectReason::kBadQuaternion);
  EXPECT_EQ(status.reject_counts[0].count, 2u);
  ASSERT_EQ(status.robots.size(), 1u);
  EXPECT_EQ(status.robots[0].keyframes_stored, 1u);
}

TEST_F(IngestPipelineTest, AfterStopIntakeEverySampleIsRefused) {
  pipeline_->StopIntake();
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kOverloaded);
}

}  // namespace
}  // namespace placegraph::ingest
