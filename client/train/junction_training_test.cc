#include "client/train/junction_training.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::train {
namespace {

JunctionTrainingOptions SmallTraining() {
  JunctionTrainingOptions o;
  o.scans.buildings = 2;
  o.scans.scans_per_class = 25;
  o.scans.building = sim::testing::SmallBuildingOptions();
  o.selection.c_grid = {5.0};
  o.selection.gamma_grid = {0.5, 1.0};
  return o;
}

TEST(TrainJunctionModel, RoundTripOnAGeneratedSetKeepsEveryPrediction) {
  Result<TrainedJunctionModel> model = TrainJunctionModel(SmallTraining());
  ASSERT_TRUE(model.ok()) << model.status().ToString();
  for (const int n : model->class_counts) EXPECT_EQ(n, 25);
  ASSERT_TRUE(model->selection.has_value());
  EXPECT_EQ(model->selection->grid.size(), 2u);

  sim::testing::TempDir dir;
  const auto path = dir.path() / "junction_model.yml.gz";
  ASSERT_TRUE(model->classifier->Save(path).ok());
  auto loaded = mapping::junctions::SvmJunctionClassifier::Load(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();

  // Scans of other buildings (another seed): same predictions from the saved model.
  JunctionTrainingOptions other = SmallTraining();
  other.scans.seed = 99;
  auto scans = sim::GenerateJunctionScanSet(other.scans);
  ASSERT_TRUE(scans.ok());
  int right = 0, total = 0;
  for (const sim::LabelledScan& s : *scans) {
    Result<core::JunctionType> before = model->classifier->Classify(s.scan);
    Result<core::JunctionType> after = (*loaded)->Classify(s.scan);
    ASSERT_EQ(before.ok(), after.ok());
    if (!before.ok()) continue;
    EXPECT_EQ(*before, *after);
    right += *before == s.truth ? 1 : 0;
    ++total;
  }
  // Even this small a model knows most junctions of buildings it never saw.
  EXPECT_GT(right, total / 2);
}

TEST(SignaturesOf, SkipsScansWithTooFewUsableBeams) {
  sim::LabelledScan good, blind;
  good.scan.angle_min_rad = -1.5707964f;
  good.scan.angle_increment_rad = 0.017453292f;
  good.scan.range_max_m = 12.f;
  good.scan.ranges_m.assign(181, 3.f);
  blind = good;
  blind.scan.ranges_m.assign(181, 0.f);  // every reading missing
  Result<SignatureSet> set = SignaturesOf({good, blind, good}, {});
  ASSERT_TRUE(set.ok());
  EXPECT_EQ(set->samples.size(), 2u);
  EXPECT_EQ(set->skipped, 1u);
}

TEST(JunctionClassNames, RoundTrip) {
  for (const core::JunctionType t : kAllJunctionClasses) EXPECT_EQ(ParseJunctionClass(JunctionClassName(t)), t);
  EXPECT_EQ(ParseJunctionClass("cross"), core::JunctionType::kCross);
  EXPECT_FALSE(ParseJunctionClass("Y").has_value());
}

}  // namespace
}  // namespace placegraph::train
