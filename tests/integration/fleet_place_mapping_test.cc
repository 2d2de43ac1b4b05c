// placegraphd's place map of three simulated robots in a generated building, scored against the
// building's rooms (360ST-Mapping Table I): the precision and recall floors, end to end.
#include <cstdio>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "client/eval/daemon_mapping.h"
#include "client/eval/eval_run.h"
#include "client/eval/mapped_run.h"
#include "client/eval/place_scorer.h"
#include "client/process/child_process.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/world.h"

namespace placegraph::testing {
namespace {

// The building is sim_test_data.h's small one (48 m x 36 m, about fifty rooms), toured in seconds.
// Measured with the 360ST defaults of d61f844 (2026-12-14 17:10 UTC), seed 1, four runs: 5586
// keyframes, precision 0.931-0.964, recall 0.964 (the daemon's timing moves a place or two), 5 s.
// The floors leave that spread and some tuning room, and catch a broken segmenter.
constexpr uint64_t kSeed = 1;
constexpr double kPrecisionFloor = 0.85;
constexpr double kRecallFloor = 0.85;

TEST(FleetPlaceMapping, ThreeRobotsThroughTheDaemonMeetThePrecisionAndRecallFloors) {
  auto world = sim::MakeGeneratedWorld(sim::testing::SmallBuildingOptions(kSeed), sim::LandmarkOptions{.seed = kSeed});
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  eval::RunOptions run_options;
  run_options.robots = 3;
  run_options.seed = kSeed;
  run_options.map_id = "fleet";
  auto run = eval::SimulateEvalRun(*world, run_options);
  ASSERT_TRUE(run.ok()) << run.status().ToString();
  ASSERT_EQ(run->robots, 3u);

  eval::DaemonRunOptions daemon;
  daemon.placegraphd = process::BinaryPath("service/daemon/placegraphd");
  daemon.domain = process::TestDomain();
  auto map = eval::MapThroughDaemon(*run, daemon);
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  ASSERT_EQ(map->keyframes.size(), run->keyframe_order.size()) << "the daemon kept every robot's keyframes";
  std::set<std::string> robots;
  for (const core::KeyframeInfo& k : map->keyframes) robots.insert(k.robot_id);
  EXPECT_EQ(robots.size(), 3u);

  const eval::PlaceScore score = eval::ScorePlaces(eval::JoinTruth(run->keyframe_order, run->true_rooms, map->map));
  std::printf("seed %llu: %zu keyframes, TP %lld FP %lld FN %lld NTN %lld RTN %lld, P %.3f R %.3f RR %.3f\n",
              static_cast<unsigned long long>(kSeed), run->keyframe_order.size(), static_cast<long long>(score.tp),
              static_cast<long long>(score.fp), static_cast<long long>(score.fn), static_cast<long long>(score.ntn),
              static_cast<long long>(score.rtn), score.precision, score.recall, score.rr);
  EXPECT_GT(score.rtn, 20) << "the fleet toured the building, not a corner of it";
  EXPECT_GE(score.precision, kPrecisionFloor);
  EXPECT_GE(score.recall, kRecallFloor);
}

}  // namespace
}  // namespace placegraph::testing
