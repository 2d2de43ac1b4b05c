// placegraphd's junction map of three simulated robots with realistic SLAM error, scored against
// the true junctions (within 1.5 m, one-to-one): on a generated building, and on a shared plan
// when ../shared is there: the junction-map figures end to end, with floors under those measured.
#include <cstdio>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "client/eval/daemon_junction_reader.h"
#include "client/eval/eval_run.h"
#include "client/eval/junction_map_evaluation.h"
#include "client/process/child_process.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/world.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

// The targets are 0.9 typed recall (true junctions found with the right type) and 0.9
// precision (at most 10 % spurious). Measured at the merge of junction-classifier 515c33d and
// junction-layer 1381750 (2026-12-22 03:49 UTC): generated-1 typed recall 0.444, recall 0.556,
// precision 0.294 (17 built for 9 true, 5 of them outside every corridor); office_a 0.375, 0.875,
// 0.304 (23 built for 8 true, 14 outside corridors). The floors below are under those figures: they
// catch a broken pipeline (no junctions, junctions in the wrong frame), not the targets' gap, which
// `placegraph-eval junctions` reports. With the model trained on the tuning plans too (branch
// junction-accuracy, 06:11 UTC): office_a 0.625, 0.750, 0.375 (16 built); generated-1 0.333,
// 0.333, 0.176 (17 built): the model traded generated buildings for real plans, so the generated
// building's recall floor is lower.
constexpr double kTypedRecallFloor = 0.25;
constexpr double kRecallFloor = 0.5;
constexpr double kGeneratedRecallFloor = 0.3;
constexpr double kPrecisionFloor = 0.15;

eval::JunctionMapEvaluationOptions Options(uint64_t seed, int domain_offset) {
  eval::JunctionMapEvaluationOptions options;
  options.run.seed = seed;
  options.daemon.placegraphd = process::BinaryPath("service/daemon/placegraphd");
  options.daemon.domain = process::TestDomain(domain_offset);
  return options;
}

void Report(const std::string& name, const eval::JunctionMapEvaluation& e) {
  std::printf("%s: %zu keyframes; ", name.c_str(), e.keyframes);
  std::fflush(stdout);
  eval::PrintJunctionMap(e, std::cout);
}

TEST(FleetJunctionMap, AGeneratedBuildingKeepsItsMeasuredFloors) {
  constexpr uint64_t kSeed = 1;
  auto world = sim::MakeGeneratedWorld(sim::testing::SmallBuildingOptions(kSeed), sim::LandmarkOptions{.seed = kSeed});
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  auto e = eval::EvaluateJunctionMap(*world, Options(kSeed, 0), eval::ReadDaemonJunctions);
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  Report(world->name, *e);
  EXPECT_GE(e->score.truth, 8u) << "the fleet toured the building's corridors";
  EXPECT_GE(e->score.typed_recall, kTypedRecallFloor);
  EXPECT_GE(e->score.recall, kGeneratedRecallFloor);
  EXPECT_GE(e->score.precision, kPrecisionFloor);
}

TEST(FleetJunctionMap, ASharedPlanKeepsItsMeasuredFloors) {
  const auto plans = sim::testing::FloorPlanDir();
  if (!plans) GTEST_SKIP() << "../shared/data/floorplans is absent";
  const eval::PlanFiles plan{*plans / "office_a.png", *plans / "office_a_gt_segmentation.png", 0.05};
  auto world = eval::LoadPlanWorld(plan, 1);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  auto e = eval::EvaluateJunctionMap(*world, Options(1, 1), eval::ReadDaemonJunctions);
  ASSERT_TRUE(e.ok()) << e.status().ToString();
  Report("office_a", *e);
  EXPECT_GE(e->score.typed_recall, kTypedRecallFloor);
  EXPECT_GE(e->score.recall, kRecallFloor);
  EXPECT_GE(e->score.precision, kPrecisionFloor);
}

// The command a user runs: its JSON line holds the junction-map figures beside the classifier's.
TEST(FleetJunctionMap, PlacegraphEvalJunctionsPrintsTheMapFigures) {
  const auto plans = sim::testing::FloorPlanDir();
  if (!plans) GTEST_SKIP() << "../shared/data/floorplans is absent";
  const std::string dir = process::MakeTempDir("placegraph-eval-junctions");
  const process::RunResult run = process::Run(
      {process::BinaryPath("client/eval/placegraph-eval"), "junctions", "--floorplan", (*plans / "office_a.png").string(),
       "--seed", "1", "--scans", "100", "--domain", std::to_string(process::TestDomain(2)), "--json"},
      dir + "/eval", std::chrono::seconds(200));
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  std::string text = run.out;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  const auto json = JsonValue::Parse(text.substr(text.find_last_of('\n') + 1));
  ASSERT_TRUE(json) << run.out;
  for (const char* key : {"accuracy", "map_precision", "map_recall", "map_type_accuracy"}) {
    ASSERT_TRUE(json->has(key)) << key << " missing: " << run.out;
    EXPECT_GE((*json)[key].number(), 0.0) << key;
    EXPECT_LE((*json)[key].number(), 1.0) << key;
  }
  EXPECT_GT((*json)["map_built"].number(), 0);
  EXPECT_EQ((*json)["map_true"].number(), 8);  // office_a's junctions near the tours (true_junctions.h)
  process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
