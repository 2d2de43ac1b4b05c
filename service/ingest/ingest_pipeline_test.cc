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

core::DetectionSet Dets(const std::string& robot, uint64_t keyframe_id, float confidence) {
  core::DetectionSet d;
  d.map_id = "floor";
  d.robot_id = robot;
  d.keyframe_id = keyframe_id;
  d.detections.resize(2);
  d.detections[0].confidence = d.detections[1].confidence = confidence;
  return d;
}

core::Scan ScanAt(const std::string& robot, uint64_t scan_id, uint64_t keyframe_id) {
  core::Scan s;
  s.map_id = "floor";
  s.robot_id = robot;
  s.scan_id = scan_id;
  s.keyframe_id = keyframe_id;
  s.angle_min_rad = -1.5f;
  s.angle_increment_rad = 0.01f;
  s.range_max_m = 12.f;
  s.ranges_m = {1.f, 2.f, 3.f};
  s.qualities = {20.f, 20.f, 20.f};
  return s;
}

core::LoopClosure Loop(const std::string& robot, uint64_t keyframe_id, const std::string& matched,
                       uint64_t matched_id) {
  core::LoopClosure l;
  l.map_id = "floor";
  l.robot_id = robot;
  l.keyframe_id = keyframe_id;
  l.matched_robot_id = matched;
  l.matched_keyframe_id = matched_id;
  l.score = 0.9f;
  return l;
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

TEST_F(IngestPipelineTest, ARepeatedEqualDetectionSetIsAReplayAndADifferentOneIsRefused) {
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  pipeline_->OnDetections(Dets("r1", 1, 0.9f));
  pipeline_->OnDetections(Dets("r1", 1, 0.9f));  // replay: ignored
  pipeline_->OnDetections(Dets("r1", 1, 0.5f));  // a second, different set
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kDuplicateDetections);
  auto stored = store_->LoadDetections("floor", core::KeyframeRef{"r1", 1});
  ASSERT_TRUE(stored.ok());
  EXPECT_EQ(stored->detections[0].confidence, 0.9f);  // the first one stands
}

TEST_F(IngestPipelineTest, ADifferentDetectionSetAfterARestartIsRefusedAndTheSameOneIgnored) {
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  pipeline_->OnDetections(Dets("r1", 1, 0.9f));
  Commit();
  Close();
  Open(false);
  pipeline_->OnDetections(Dets("r1", 1, 0.9f));
  pipeline_->OnDetections(Dets("r1", 1, 0.4f));
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kDuplicateDetections);
}

TEST_F(IngestPipelineTest, TwoDifferentDetectionSetsWaitingForOneKeyframeKeepTheFirst) {
  pipeline_->OnDetections(Dets("r1", 1, 0.9f));
  pipeline_->OnDetections(Dets("r1", 1, 0.3f));
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kDuplicateDetections);
  auto stored = store_->LoadDetections("floor", core::KeyframeRef{"r1", 1});
  ASSERT_TRUE(stored.ok());
  EXPECT_EQ(stored->detections[0].confidence, 0.9f);
}

TEST_F(IngestPipelineTest, DetectionsOfARobotThatNeverSendsKeyframesAreRefusedAfterTheWait) {
  pipeline_->OnDetections(Dets("silent", 5, 0.9f));
  pipeline_->Tick();
  EXPECT_TRUE(Rejects().empty());
  now_ns_ += std::chrono::nanoseconds(IngestOptions{}.max_keyframe_wait).count() + 2'000'000'000;
  pipeline_->Tick();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kUnknownKeyframe);
  EXPECT_EQ(Rejects()[0].robot_id, "silent");
  pipeline_->OnKeyframe(Kf("floor", "silent", 5));  // too late: the set is gone, not stored
  Commit();
  EXPECT_FALSE(store_->LoadDetections("floor", core::KeyframeRef{"silent", 5}).ok());
}

TEST_F(IngestPipelineTest, AFloodOfDetectionsForMissingKeyframesReleasesItsOwnOldestNotAnothersSamples) {
  const size_t share = IngestOptions{}.max_pending.samples_per_robot;
  for (size_t i = 1; i <= share + 2; ++i) pipeline_->OnDetections(Dets("flood", 100 + i, 0.9f));
  pipeline_->OnDetections(Dets("other", 1, 0.9f));  // another robot still gets its share
  pipeline_->Tick();  // sends the rejects of what was released
  ASSERT_EQ(Rejects().size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(Rejects()[i].reason, core::RejectReason::kOverloaded);
    EXPECT_EQ(Rejects()[i].robot_id, "flood");
    EXPECT_EQ(Rejects()[i].sample_id, 101 + i);  // the oldest first
  }
  pipeline_->OnKeyframe(Kf("floor", "other", 1));
  Commit();
  EXPECT_TRUE(store_->LoadDetections("floor", core::KeyframeRef{"other", 1}).ok());
  EXPECT_EQ(pipeline_->StatusReply().pending_samples, share);
}

TEST_F(IngestPipelineTest, AScanWaitsForItsKeyframeAndIsRefusedWhenTheRobotMovesPastIt) {
  pipeline_->OnScan(ScanAt("r1", 1, 1));  // before keyframe 1: held
  pipeline_->OnScan(ScanAt("r1", 2, 2));  // keyframe 2 never comes
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  pipeline_->OnKeyframe(Kf("floor", "r1", 3));
  pipeline_->OnScan(ScanAt("r1", 3, 0));  // no keyframe: stored as it is
  Commit();
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kUnknownKeyframe);
  EXPECT_EQ(Rejects()[0].kind, core::SampleKind::kScan);
  EXPECT_EQ(Rejects()[0].sample_id, 2u);
  EXPECT_TRUE(store_->LoadScan("floor", "r1", 1).ok());
  EXPECT_FALSE(store_->LoadScan("floor", "r1", 2).ok());
}

TEST_F(IngestPipelineTest, ALoopClosureToAKeyframeOrRobotThatDoesNotExistIsRefused) {
  pipeline_->OnKeyframe(Kf("floor", "r1", 1));
  pipeline_->OnKeyframe(Kf("floor", "r1", 2));
  pipeline_->OnLoopClosure(Loop("r1", 2, "r1", 1));      // stored
  pipeline_->OnLoopClosure(Loop("r1", 2, "ghost", 1));   // no such robot
  pipeline_->OnLoopClosure(Loop("r1", 2, "r1", 40));     // no such keyframe
  pipeline_->OnLoopClosure(Loop("r1", 2, "r2", 1));      // r2's keyframe 1 comes later: waits
  pipeline_->OnKeyframe(Kf("floor", "r2", 1));
  Commit();
  EXPECT_TRUE(Rejects().empty());  // another robot's keyframe may still come: they wait
  now_ns_ += std::chrono::nanoseconds(IngestOptions{}.max_keyframe_wait).count() + 2'000'000'000;
  pipeline_->Tick();
  ASSERT_EQ(Rejects().size(), 2u);
  for (const auto& r : Rejects()) EXPECT_EQ(r.reason, core::RejectReason::kUnknownKeyframe);
  for (const auto& r : Rejects()) EXPECT_EQ(r.robot_id, "r1");  // the sender, not the robot waited for
  Commit();
  EXPECT_TRUE(store_->LoadLoopClosure("floor", {"r1", 2}, {"r1", 1}).ok());
  EXPECT_TRUE(store_->LoadLoopClosure("floor", {"r1", 2}, {"r2", 1}).ok());
  EXPECT_FALSE(store_->LoadLoopClosure("floor", {"r1", 2}, {"ghost", 1}).ok());
}

TEST_F(IngestPipelineTest, AnUndecodableSampleIsRefusedToTheRobotItsWriterAnnouncedAndCounted) {
  pipeline_->OnUndecodable({core::SampleKind::kKeyframe, "00aa", "floor", "r1", "malformed CDR"});
  pipeline_->OnUndecodable({core::SampleKind::kScan, "00bb", "", "", "malformed CDR"});
  ASSERT_EQ(Rejects().size(), 1u);  // the unknown writer has nobody to tell
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kUndecodable);
  EXPECT_EQ(Rejects()[0].robot_id, "r1");
  core::MapQueryReply status = pipeline_->StatusReply();
  EXPECT_EQ(status.undecodable_total, 2u);
  ASSERT_EQ(status.undecodable.size(), 2u);
}

TEST_F(IngestPipelineTest, AnIdentityMismatchIsRefusedCountedAndNotStored) {
  pipeline_->OnIdentityMismatch(
      {core::SampleKind::kKeyframe, "00aa", "floor", "r2", 7, "r1"});
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kRobotIdentityMismatch);
  EXPECT_EQ(Rejects()[0].robot_id, "r2");
  EXPECT_EQ(Rejects()[0].sample_id, 7u);
  EXPECT_NE(Rejects()[0].message.find("'r1'"), std::string::npos) << Rejects()[0].message;
  Commit();
  core::MapQueryReply status = pipeline_->StatusReply();
  EXPECT_EQ(status.rejects_total, 1u);
  auto stored = store_->LoadKeyframes("floor");
  ASSERT_TRUE(stored.ok());
  EXPECT_TRUE(stored->empty());
}

TEST_F(IngestPipelineTest, ARefusedIdIsReportedEscapedAndCut) {
  core::Keyframe k = Kf("floor", std::string("r\x1b[2J") + std::string(70, 'x'), 1);
  pipeline_->OnKeyframe(k);
  ASSERT_EQ(Rejects().size(), 1u);
  EXPECT_EQ(Rejects()[0].reason, core::RejectReason::kBadRobotId);
  EXPECT_LE(Rejects()[0].robot_id.size(), 64u);
  EXPECT_EQ(Rejects()[0].robot_id.find('\x1b'), std::string::npos);
  EXPECT_EQ(Rejects()[0].robot_id.substr(0, 9), "r\\x1b[2Jx");
}

}  // namespace
}  // namespace placegraph::ingest
