// The daemon path against a real placegraphd over DDS (loopback profile, the test's own domain).
#include "client/eval/daemon_mapping.h"

#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "client/eval/default_segmenter.h"
#include "client/eval/eval_commands.h"
#include "client/eval/eval_test_data.h"
#include "client/eval/place_evaluation.h"
#include "client/process/child_process.h"
#include "client/sim/run_file/run_file.h"
#include "client/sim/sensor_profile.h"
#include "tests/testing/daemon_process.h"

namespace placegraph::eval {
namespace {

namespace pt = placegraph::testing;

DaemonRunOptions DaemonOptions(int domain_offset) {
  DaemonRunOptions options;
  options.placegraphd = process::BinaryPath("service/daemon/placegraphd");
  options.domain = process::TestDomain(domain_offset);
  return options;
}

Result<EvalRun> TwoRoomRun(const std::filesystem::path& dir, sim::World& world) {
  auto loaded = LoadPlanWorld(testing::WriteTwoRoomPlan(dir), 3);
  if (!loaded.ok()) return loaded.status();
  world = std::move(loaded).value();
  RunOptions options;
  options.robots = 2;
  options.seed = 3;
  options.map_id = "two-rooms";
  return SimulateEvalRun(world, options);
}

TEST(MapThroughDaemon, EveryKeyframeComesBackWithItsPose) {
  testing::TempDir dir;
  sim::World world;
  auto run = TwoRoomRun(dir.path(), world);
  ASSERT_TRUE(run.ok()) << run.status().ToString();
  auto map = MapThroughDaemon(*run, DaemonOptions(0));
  ASSERT_TRUE(map.ok()) << map.status().ToString();
  ASSERT_EQ(map->keyframes.size(), run->keyframe_order.size());
  std::map<core::KeyframeRef, Eigen::Vector3d> published;
  for (const RunSample& s : run->samples) {
    if (const core::Keyframe* k = KeyframeOf(s)) published[{k->robot_id, k->keyframe_id}] = k->pose.translation;
  }
  for (const core::KeyframeInfo& k : map->keyframes) {
    auto it = published.find({k.robot_id, k.keyframe_id});
    ASSERT_NE(it, published.end()) << k.robot_id << " " << k.keyframe_id;
    EXPECT_NEAR((k.pose.translation - it->second).norm(), 0.0, 1e-9);
  }
}

TEST(MapThroughDaemon, MissingBinaryIsRefusedBeforeAnythingStarts) {
  DaemonRunOptions options = DaemonOptions(0);
  options.placegraphd = "/nonexistent/placegraphd";
  auto map = MapThroughDaemon(EvalRun{}, options);
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.status().code(), ErrorCode::kInvalidArgument);
}

class ViaDaemon : public ::testing::TestWithParam<mapping::st360::Ablation> {};

TEST_P(ViaDaemon, ScoresEqualTheOfflineRunsForTheSameSeed) {
  // The default segmenter and a daemon that segments are what this test exists to check: their
  // absence is a failure, not a skip.
  auto probe = CreateDefaultSegmenter(GetParam());
  ASSERT_TRUE(probe.ok()) << "no place segmenter for the offline run: " << probe.status().message();
  testing::TempDir dir;
  PlaceEvaluationOptions options;
  options.plan = testing::WriteTwoRoomPlan(dir.path());
  if (auto plans = testing::FloorPlanDir()) {
    options.plan = {*plans / "Freiburg52_scan.png", *plans / "Freiburg52_scan_gt_segmentation.png", 0.05};
  }
  options.robots = 3;
  options.seed = 2;
  options.ablation = GetParam();
  auto offline = EvaluatePlaces(options, CreateDefaultSegmenter);
  ASSERT_TRUE(offline.ok()) << offline.status().ToString();
  options.via_daemon = true;
  options.daemon = DaemonOptions(1);
  auto via_daemon = EvaluatePlaces(options, CreateDefaultSegmenter);
  ASSERT_TRUE(via_daemon.ok()) << via_daemon.status().ToString();
  const PlaceScore& a = offline->runs[0].score;
  const PlaceScore& b = via_daemon->runs[0].score;
  EXPECT_EQ(a.tp, b.tp);
  EXPECT_EQ(a.fp, b.fp);
  EXPECT_EQ(a.fn, b.fn);
  EXPECT_EQ(a.ntn, b.ntn);
  EXPECT_EQ(a.rtn, b.rtn);
  // placegraphd stores the category guess the offline run makes from the same places.
  EXPECT_GT(a.categories_judged, 0);
  EXPECT_EQ(a.categories_judged, b.categories_judged);
  EXPECT_DOUBLE_EQ(a.category_accuracy, b.category_accuracy);
}

INSTANTIATE_TEST_SUITE_P(Ablations, ViaDaemon, ::testing::Values(mapping::st360::Ablation::kNone, mapping::st360::Ablation::kNoMerging),
                         [](const auto& info) { return std::string(AblationName(info.param)); });

// README "The map of a run": robots publishing at once, however DDS interleaves their topics and
// in whatever order they start, give one map; a robot late by more than the start-up wait joins a
// map already made, and the map may differ by the stated bound.
// The map with its places numbered in the order of their first keyframe (KeyframeRef order): the
// same partition, edges and categories compare equal whatever ids the daemon gave.
MappedRun Renumbered(const MappedRun& m) {
  std::map<uint64_t, uint64_t> id;
  MappedRun r;
  for (const auto& [k, place] : m.place_of) {
    if (place == 0) continue;
    id.emplace(place, id.size() + 1);
    r.place_of[k] = id.at(place);
  }
  for (const auto& [a, b] : m.edges) {
    if (id.count(a) && id.count(b)) r.edges.push_back(std::minmax(id.at(a), id.at(b)));
  }
  std::sort(r.edges.begin(), r.edges.end());
  for (const auto& [place, category] : m.category_of) {
    if (id.count(place)) r.category_of[id.at(place)] = category;
  }
  return r;
}

TEST(MapThroughDaemon, EveryArrivalOfOneRunGivesTheSamePlaces) {
  testing::TempDir dir;
  PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  if (auto plans = testing::FloorPlanDir()) {
    plan = {*plans / "Freiburg52_scan.png", *plans / "Freiburg52_scan_gt_segmentation.png", 0.05};
  }
  auto world = LoadPlanWorld(plan, 2);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  RunOptions run_options;
  run_options.robots = 3;
  run_options.seed = 2;
  run_options.map_id = "arrivals";
  sim::ApplySensorProfile(sim::SensorProfile::kRealistic, run_options.simulation);  // detections come late too
  auto run = SimulateEvalRun(*world, run_options);
  ASSERT_TRUE(run.ok()) << run.status().ToString();

  // 25 times real time: DDS's jitter (and the 20 ms pauses of the bursts, 0.5 s of stamp time) stays
  // within the start-up wait (2 s) and the watermark (5 s) the sequencer promises its order for.
  constexpr double kSpeedup = 25.0;
  std::vector<std::pair<std::string, ArrivalPlan>> plans = {
      {"together", ArrivalPlan{.speedup = kSpeedup}},
      {"detections before their keyframes", ArrivalPlan{.speedup = kSpeedup, .detections_first = true}},
      {"reverse start, 20 ms apart",
       ArrivalPlan{.speedup = kSpeedup, .stagger = std::chrono::milliseconds(20), .reverse_start = true}},
      {"bursts of 7", ArrivalPlan{.speedup = kSpeedup, .burst = 7}}};
  std::optional<MappedRun> first;
  for (const auto& [name, arrival] : plans) {
    DaemonRunOptions options = DaemonOptions(3);
    options.arrival = arrival;
    auto map = MapThroughDaemon(*run, options);
    ASSERT_TRUE(map.ok()) << name << ": " << map.status().ToString();
    ASSERT_FALSE(map->map.place_of.empty()) << name;
    if (!first) {
      first = map->map;
      continue;
    }
    // Bursts under a loaded machine have made one more place (merged away) and so shifted the
    // ids after it: the places themselves are asserted equal, the ids for the other arrivals.
    const bool ids_asserted = arrival.burst == 0;
    const MappedRun got = ids_asserted ? map->map : Renumbered(map->map);
    const MappedRun want = ids_asserted ? *first : Renumbered(*first);
    EXPECT_EQ(got.place_of, want.place_of) << name << ": another keyframe partition or numbering";
    EXPECT_EQ(got.edges, want.edges) << name;
    EXPECT_EQ(got.category_of, want.category_of) << name;
  }
}

TEST(ScoreCommand, ScoresTheMapARunningDaemonKeepsFromTheRunFileOrThePoses) {
  testing::TempDir dir;
  auto world = LoadPlanWorld(testing::WriteTwoRoomPlan(dir.path()), 3);
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  sim::SimulationOptions options;
  options.seed = 3;
  options.fleet.tour.num_robots = 2;
  options.fleet.robot.map_id = "two-rooms";
  auto simulated = sim::SimulateRun(*world, options);
  ASSERT_TRUE(simulated.ok()) << simulated.status().ToString();
  const auto run_file = dir.path() / "two_rooms.run";
  ASSERT_TRUE(sim::run_file::WriteRunFile(*simulated, run_file).ok());
  const EvalRun run = ToEvalRun(*simulated);

  pt::DaemonProcess daemon(dir.path().string(), process::TestDomain(2));
  ASSERT_TRUE(daemon.Start());
  {
    ClientOptions client_options;
    client_options.domain_id = daemon.domain();
    client_options.require_loopback = true;
    auto client = Client::Create(client_options);
    ASSERT_TRUE(client.ok()) << client.status().ToString();
    ASSERT_TRUE((*client)->CreateMap(run.map_id).ok());
    for (const RunSample& s : run.samples) {
      if (const core::Keyframe* k = KeyframeOf(s)) {
        ASSERT_TRUE((*client)->PublishKeyframe(*k).ok());
      }
    }
    ASSERT_TRUE((*client)->WaitForAcks(std::chrono::seconds(60)).ok());
  }
  const std::string domain = std::to_string(daemon.domain());
  for (const std::vector<std::string>& truth_flags :
       {std::vector<std::string>{"--run", run_file.string()},
        std::vector<std::string>{"--map", run.map_id, "--floorplan", (dir.path() / "two_rooms.png").string()}}) {
    std::vector<std::string> args = truth_flags;
    args.insert(args.end(), {"--domain", domain, "--png", (dir.path() / "score.png").string()});
    std::ostringstream out, err;
    ASSERT_EQ(RunScoreCommand(args, out, err), kExitOk) << err.str();
    auto json = testing::LastJsonLine(out.str());
    ASSERT_TRUE(json) << out.str();
    EXPECT_EQ((*json)["truth"].string(), truth_flags[0] == "--run" ? "run" : "poses");
    EXPECT_EQ((*json)["map"].string(), run.map_id);
    EXPECT_EQ((*json)["keyframes"].number(), static_cast<double>(run.keyframe_order.size()));
    EXPECT_EQ((*json)["rtn"].number(), 2);  // both rooms
    EXPECT_EQ((*json)["tp"].number() + (*json)["fp"].number(), (*json)["ntn"].number());
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "score.png"));
  }
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
}

TEST(ScoreCommand, UnknownMapFails) {
  testing::TempDir dir;
  testing::WriteTwoRoomPlan(dir.path());
  pt::DaemonProcess daemon(dir.path().string(), process::TestDomain(3));
  ASSERT_TRUE(daemon.Start());
  std::ostringstream out, err;
  const int exit_code = RunScoreCommand({"--map", "nowhere", "--floorplan", (dir.path() / "two_rooms.png").string(),
                                         "--domain", std::to_string(daemon.domain())},
                                        out, err);
  EXPECT_EQ(exit_code, kExitFailed);
  EXPECT_NE(err.str().find("nowhere"), std::string::npos) << err.str();
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
}

}  // namespace
}  // namespace placegraph::eval
