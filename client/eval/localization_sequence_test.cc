#include "client/eval/localization_sequence.h"

#include <numbers>
#include <gtest/gtest.h>

#include "client/eval/eval_test_data.h"
#include "client/eval/junction_evaluation.h"
#include "client/eval/localization_test_data.h"
#include "service/mapping/junctions/junction_classifier_factory.h"

namespace placegraph::eval {
namespace {

using testing::kNorth;
using testing::kTee;
using testing::kWest;

constexpr uint16_t kChair = 56;

// A robot with perfect SLAM and a detector that misses nothing, on the T of corridors, with one
// chair 4 m along the west arm, 0.8 m left of a robot driving east.
class LocalizationSequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    mapping::junctions::JunctionClassifierOptions model;
    model.model_path = DefaultJunctionModelPath().string();
    auto classifier = mapping::junctions::CreateJunctionClassifier(model);
    ASSERT_TRUE(classifier.ok()) << classifier.status().ToString();
    classifier_ = std::move(classifier).value();
    sensors_.world = &world_;
    sensors_.objects = &objects_;
    sensors_.classifier = classifier_.get();
    sensors_.simulation.detections.miss_probability = 0;
    sensors_.simulation.detections.false_positives_per_frame = 0;
    sensors_.simulation.detections.confusion_probability = 0;
    sensors_.simulation.detections.bearing_noise_deg = 0;
    perfect_.object_miss_probability = 0;
    perfect_.false_positive_rate = 0;
  }

  Result<ObservedSequence> Observe(const SequenceObservationOptions& options, uint64_t seed = 1) {
    auto walk = MakeCorridorWalk(graph_, kWest,
                                 {testing::EdgeBetween(graph_, kWest, kTee), testing::EdgeBetween(graph_, kNorth, kTee)},
                                 false, 0, 0.5);
    EXPECT_TRUE(walk.ok());
    sim::Rng rng(seed);
    return ObserveWalk(*walk, graph_, sensors_, options, rng);
  }

  testing::TempDir dir_;
  sim::World world_ = testing::TCorridorWorld(dir_.path());
  TrueCorridorGraph graph_ = testing::TCorridorGraph(world_);
  std::vector<sim::PlacedObject> objects_{{kChair, {5.0, 5.8}, 1}};
  std::unique_ptr<mapping::junctions::JunctionClassifierInterface> classifier_;
  SequenceSensors sensors_;
  SequenceObservationOptions perfect_;
};

TEST_F(LocalizationSequenceTest, ReportsWhatThePerfectRobotMet) {
  auto seen = Observe(perfect_);
  ASSERT_TRUE(seen.ok()) << seen.status().ToString();
  const core::LocalizeRequest& r = seen->request;
  EXPECT_TRUE(r.first_node_detected);
  EXPECT_EQ(r.first_junction, core::JunctionType::kEnd);
  ASSERT_EQ(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].junction, core::JunctionType::kT);
  EXPECT_EQ(r.steps[1].junction, core::JunctionType::kEnd);
  EXPECT_NEAR(r.steps[0].travelled_m, 9.0, 0.6);
  EXPECT_NEAR(r.steps[0].turn_rad, std::numbers::pi / 2, 10 * std::numbers::pi / 180);  // left into the north arm
  EXPECT_EQ(r.steps[1].turn_rad, 0.f);                          // nothing after the last node
  ASSERT_EQ(r.steps[0].objects.size(), 1u);
  EXPECT_EQ(r.steps[0].objects[0].class_id, kChair);
  EXPECT_NEAR(r.steps[0].objects[0].d_n_m, 4.0, 0.2);
  EXPECT_NEAR(r.steps[0].objects[0].d_e_m, 0.8, 0.2);
  EXPECT_TRUE(r.steps[1].objects.empty());  // behind the robot once it turned north
  EXPECT_EQ(seen->diagnostics.nodes_mistyped, 0u);
}

TEST_F(LocalizationSequenceTest, MissingEveryObjectReportsNone) {
  SequenceObservationOptions blind = perfect_;
  blind.object_miss_probability = 1.0;
  auto seen = Observe(blind);
  ASSERT_TRUE(seen.ok());
  EXPECT_TRUE(seen->request.steps[0].objects.empty());
  EXPECT_EQ(seen->diagnostics.objects_placed, 1u);
}

TEST_F(LocalizationSequenceTest, FalsePositivesAddObjectsAlongTheSegment) {
  SequenceObservationOptions noisy = perfect_;
  noisy.false_positive_rate = 1.0;
  auto seen = Observe(noisy);
  ASSERT_TRUE(seen.ok());
  ASSERT_EQ(seen->request.steps[0].objects.size(), 2u);
  for (const core::ObservedObject& o : seen->request.steps[0].objects) {
    EXPECT_GE(o.d_n_m, 0.f);
    EXPECT_LE(o.d_n_m, seen->request.steps[0].travelled_m);
  }
}

TEST_F(LocalizationSequenceTest, StartedInsideAnEdgeLeavesTheFirstNodeUndetected) {
  auto walk = MakeCorridorWalk(graph_, kWest, {testing::EdgeBetween(graph_, kWest, kTee)}, true, 0.5, 0.5);
  ASSERT_TRUE(walk.ok());
  sim::Rng rng(1);
  auto seen = ObserveWalk(*walk, graph_, sensors_, perfect_, rng);
  ASSERT_TRUE(seen.ok());
  EXPECT_FALSE(seen->request.first_node_detected);
  EXPECT_EQ(seen->request.first_junction, core::JunctionType::kNone);
  EXPECT_NEAR(seen->request.steps[0].travelled_m, 4.5, 0.5);
}

TEST_F(LocalizationSequenceTest, RefusesAMissProbabilityAboveOne) {
  SequenceObservationOptions bad = perfect_;
  bad.object_miss_probability = 1.5;
  auto seen = Observe(bad);
  EXPECT_EQ(seen.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(seen.status().message().find("object_miss_probability"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::eval
