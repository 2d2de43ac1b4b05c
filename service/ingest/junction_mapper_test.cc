// The junction layer in the mapping worker on a real SQLite file, fed by the real ingest pipeline:
// junctions and corridor edges stored with their places and announced, and rebuilt alike on a
// restart. The laser classifier's stand-in answers from the scan pose (a T within 1.5 m of x = 5, a dead
// end from x = 14.5): what scans show is the classifier's business, tested in mapping/junctions/.
// A plant and a bench stand along the corridor; each keyframe's detections see them exactly.
#include "service/ingest/junction_mapper.h"

#include <filesystem>
#include <mutex>
#include <numbers>

#include <gtest/gtest.h>

#include "service/ingest/ingest_pipeline.h"
#include "service/ingest/mapping_worker.h"
#include "service/mapping/edge_objects/test_scene.h"
#include "service/mapping/place_segmenter_factory.h"
#include "storage/sqlite/create_sqlite_map_store.h"

namespace placegraph::ingest {
namespace {

class ClassifierByPosition final : public mapping::junctions::JunctionClassifierInterface {
 public:
  Result<core::JunctionType> Classify(const core::Scan& scan) const override {
    const double x = scan.pose.translation.x();
    if (std::abs(x - 5.0) <= 1.5) return core::JunctionType::kT;
    if (x >= 14.5) return core::JunctionType::kEnd;
    return core::JunctionType::kNone;
  }
};

// A potted plant left of the corridor, a bench right of it, between the T and the dead end.
const std::vector<mapping::edge_objects::testing::SceneObject> kObjects = {{58, {9.0, 1.2}}, {13, {11.0, -1.0}}};

class JunctionMapperTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() / ("junction-mapper-" + std::to_string(::getpid()) + ".db")).string();
    std::filesystem::remove(path_);
    storage::MapStoreOptions so;
    so.path = path_;
    store_ = std::move(storage::CreateSqliteMapStore(so)).value();
    IngestOptions options;
    options.ack_min_interval_ns = 0;
    pipeline_ = std::make_unique<IngestPipeline>(
        options, store_.get(), [](const core::Reject&) {}, [](const core::Ack&) {},
        [this] { return now_ns_ += 1'000'000; },
        [this](const std::string&, MappingSample sample) { worker_->Submit(std::move(sample)); });
    store_->SetCommitCallback([this](const storage::CommittedBatch& b) { pipeline_->OnCommitted(b); });
    ASSERT_TRUE(pipeline_->Start().ok());
    ASSERT_TRUE(pipeline_->CreateMap("floor").ok());
    StartWorker();
  }
  void TearDown() override {
    worker_->Stop();
    store_->Close();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path_ + suffix);
  }
  void StartWorker() {
    if (worker_) worker_->Stop();
    worker_ = std::make_unique<MappingWorker>(
        "floor", mapping::CreatePlaceSegmenter({}), store_.get(),
        [this](core::MapEvent e) {
          std::lock_guard<std::mutex> lock(mutex_);
          events_.push_back(std::move(e));
        },
        RebuildOptions{}, std::make_unique<mapping::junction_layer::JunctionLayer>(
                              mapping::junction_layer::JunctionLayerOptions{}, &classifier_));
    ASSERT_TRUE(worker_->Rebuild().ok());
    worker_->Start();
  }
  // r1 walks a corridor to x = 15 and back, a keyframe and its scan every 0.5 m (turning round
  // on the spot at the end).
  void Patrol() {
    std::vector<std::pair<double, double>> poses;  // x, yaw
    for (int i = 0; i <= 30; ++i) poses.emplace_back(0.5 * i, 0.0);
    for (int t = 1; t <= 6; ++t) poses.emplace_back(15.0, t * std::numbers::pi / 6);
    for (int i = 29; i >= 0; --i) poses.emplace_back(0.5 * i, std::numbers::pi);
    for (const auto& [x, yaw] : poses) {
      ++id_;
      core::Keyframe k;
      k.map_id = "floor";
      k.robot_id = "r1";
      k.keyframe_id = id_;
      k.stamp_ns = static_cast<int64_t>(id_) * 100'000'000;
      k.pose = core::Pose::Planar(x, 0.0, yaw);
      for (uint64_t l = 1; l <= 40; ++l) k.landmark_ids.push_back(l);
      pipeline_->OnKeyframe(k);
      core::DetectionSet seen;
      seen.map_id = "floor";
      seen.robot_id = "r1";
      seen.keyframe_id = id_;
      seen.stamp_ns = k.stamp_ns;
      seen.detections = mapping::edge_objects::testing::SeenFrom({x, 0.0}, yaw, kObjects);
      pipeline_->OnDetections(seen);
      core::Scan scan;
      scan.map_id = "floor";
      scan.robot_id = "r1";
      scan.scan_id = id_;
      scan.keyframe_id = id_;
      scan.stamp_ns = k.stamp_ns;
      scan.pose = k.pose;
      scan.angle_min_rad = -1.5708f;
      scan.angle_increment_rad = 0.0174533f;
      scan.range_max_m = 12.f;
      scan.ranges_m.assign(181, 1.f);
      scan.qualities.assign(181, 50.f);
      pipeline_->OnScan(scan);
    }
    ASSERT_TRUE(store_->Flush().ok());
    worker_->WaitIdle();
  }
  std::vector<core::MapEvent> JunctionEvents() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<core::MapEvent> junctions;
    for (const core::MapEvent& e : events_) {
      if (e.entity == core::EntityKind::kJunction) junctions.push_back(e);
    }
    return junctions;
  }

  ClassifierByPosition classifier_;
  std::string path_;
  std::unique_ptr<storage::MapStoreInterface> store_;
  std::unique_ptr<IngestPipeline> pipeline_;
  std::unique_ptr<MappingWorker> worker_;
  std::mutex mutex_;
  std::vector<core::MapEvent> events_;
  int64_t now_ns_ = 0;
  uint64_t id_ = 0;
};

TEST_F(JunctionMapperTest, JunctionsAndTheirCorridorEdgeAreStoredWithTheirPlaceAndAnnounced) {
  Patrol();
  auto layer = store_->ListJunctionLayer("floor");
  ASSERT_TRUE(layer.ok()) << layer.status().ToString();
  ASSERT_EQ(layer->junctions.size(), 2u);
  EXPECT_EQ(layer->junctions[0].type, core::JunctionType::kT);
  EXPECT_NEAR(layer->junctions[0].x, 5.0, 0.3);
  EXPECT_EQ(layer->junctions[1].type, core::JunctionType::kEnd);
  auto places = store_->ListPlaces("floor");
  ASSERT_TRUE(places.ok());
  ASSERT_FALSE(places->empty());
  for (const core::JunctionInfo& j : layer->junctions) {
    EXPECT_NE(j.place_id, 0u) << "junction " << j.junction_id << " lies in a place";
    EXPECT_TRUE(std::any_of(places->begin(), places->end(), [&](const auto& p) { return p.place_id == j.place_id; }));
  }
  ASSERT_EQ(layer->edges.size(), 1u);
  EXPECT_EQ(layer->edges[0].edge_id, core::kCorridorEdgeIdBase + 1);
  EXPECT_NEAR(layer->edges[0].length_m, 9.5, 1.0);
  EXPECT_EQ((*store_->ListMaps())[0].junctions, 2u) << "the maps listing counts them";
  const std::vector<core::MapEvent> events = JunctionEvents();
  ASSERT_GE(events.size(), 2u);
  EXPECT_EQ(events[0].kind, core::EventKind::kCreated);
  EXPECT_EQ(events[0].entity_id, 1u);
  EXPECT_NE(events[0].detail.find("junction 1: T at"), std::string::npos) << events[0].detail;
}

TEST_F(JunctionMapperTest, ObjectsAlongTheCorridorAreStoredOnItsEdgeFromTheTAndAnnouncedWithIt) {
  Patrol();
  auto layer = store_->ListJunctionLayer("floor");
  ASSERT_TRUE(layer.ok()) << layer.status().ToString();
  ASSERT_EQ(layer->edges.size(), 1u);
  ASSERT_EQ(layer->edge_objects.size(), 2u);
  const double t_x = layer->junctions[0].x;
  for (const core::EdgeObject& o : layer->edge_objects) {
    EXPECT_EQ(o.edge_id, layer->edges[0].edge_id);
    EXPECT_EQ(o.reference_junction, layer->edges[0].from_id);
    EXPECT_EQ(o.visibility, 0) << "seen walking out and back";
    EXPECT_EQ(o.observations, 2u);
    const auto& truth = o.class_id == 58 ? kObjects[0] : kObjects[1];
    EXPECT_NEAR(o.d_n_m, truth.position.x() - t_x, 0.05) << "class " << o.class_id;
    EXPECT_NEAR(o.d_e_m, truth.position.y(), 0.05) << "class " << o.class_id;
  }
  bool announced = false;
  std::lock_guard<std::mutex> lock(mutex_);
  for (const core::MapEvent& e : events_) {
    if (e.entity == core::EntityKind::kEdge && e.detail.find("object 1 (class") != std::string::npos) announced = true;
  }
  EXPECT_TRUE(announced) << "an edge event names its new objects";
}

TEST_F(JunctionMapperTest, ARestartRebuildsTheSameJunctionLayerAndAnnouncesNoChange) {
  Patrol();
  auto before = store_->ListJunctionLayer("floor");
  ASSERT_TRUE(before.ok());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    events_.clear();
  }
  StartWorker();  // replays the mapping log into a fresh segmenter and junction layer
  auto after = store_->ListJunctionLayer("floor");
  ASSERT_TRUE(after.ok());
  EXPECT_EQ(after->junctions, before->junctions);
  EXPECT_EQ(after->edges, before->edges);
  EXPECT_EQ(after->edge_objects, before->edge_objects) << "the same objects, ids and places";
  EXPECT_FALSE(before->edge_objects.empty());
  EXPECT_TRUE(JunctionEvents().empty());
  // And it goes on from where it was: the next patrol adds traversals to the same edge.
  Patrol();
  auto later = store_->ListJunctionLayer("floor");
  ASSERT_TRUE(later.ok());
  ASSERT_EQ(later->edges.size(), 1u);
  EXPECT_GT(later->edges[0].traversals, before->edges[0].traversals);
}

}  // namespace
}  // namespace placegraph::ingest
