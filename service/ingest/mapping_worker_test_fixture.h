// The mapping worker's test fixture: a real SQLite file fed by the real ingest pipeline, and a
// recording segmenter noting the order it takes its inputs in (mapping_worker_*_test.cc).
#ifndef PLACEGRAPH_SERVICE_INGEST_MAPPING_WORKER_TEST_FIXTURE_H_
#define PLACEGRAPH_SERVICE_INGEST_MAPPING_WORKER_TEST_FIXTURE_H_
#include <unistd.h>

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

namespace placegraph::ingest::testing {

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
inline core::Scan ScanAt(const std::string& robot_id, uint64_t scan_id, uint64_t keyframe_id, const core::Pose& pose) {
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
inline core::Keyframe StepOfRobotTwo(uint64_t id) {
  core::Keyframe k;
  k.map_id = "floor";
  k.robot_id = "r2";
  k.keyframe_id = id;
  k.pose = core::Pose::Planar(0.5 * static_cast<double>(id), 0.0, 0.0);
  k.landmark_ids = {1, 2, 3, 4};
  return k;
}

inline std::vector<std::string> WithoutFlushes(std::vector<std::string> inputs) {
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


}  // namespace placegraph::ingest::testing

#endif  // PLACEGRAPH_SERVICE_INGEST_MAPPING_WORKER_TEST_FIXTURE_H_
