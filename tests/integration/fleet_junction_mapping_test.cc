// placegraphd's junction layer from three simulated robots in a generated building, against the
// building's true junctions: the robots publish keyframes and their laser scans through DDS, the
// daemon classifies and clusters them with the shipped model, `placegraph junctions` lists them.
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/eval/junction_map_scorer.h"
#include "client/process/child_process.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/simulation_run.h"
#include "client/sim/world.h"
#include "service/mapping/junction_layer/junction_layer.h"
#include "service/mapping/place_category_guesser.h"
#include "service/mapping/place_segmenter_factory.h"
#include "service/mapping/junctions/junction_classifier_factory.h"
#include "tests/integration/publish_fleet.h"
#include "tests/integration/settled_listing.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

constexpr uint64_t kSeed = 1;
using eval::JunctionMapScore;
using eval::JunctionPoint;

// The generated building's true junctions as the scorer takes them.
std::vector<JunctionPoint> TruePoints(const sim::World& world) {
  std::vector<JunctionPoint> points;
  for (const sim::GeneratedJunction& j : world.junctions) points.push_back({j.type, j.position});
  return points;
}

// eval::ScoreJunctionMap with the 1.5 m radius (one scorer for the eval and these tests).
JunctionMapScore Score(const sim::World& world, const std::vector<JunctionPoint>& built) {
  Result<JunctionMapScore> score = eval::ScoreJunctionMap(built, TruePoints(world), eval::JunctionMapScorerOptions{});
  EXPECT_TRUE(score.ok()) << score.status().ToString();
  return score.ok() ? *score : JunctionMapScore{};
}

std::string ModelPath() {
  const char* source = std::getenv("PLACEGRAPH_SOURCE_DIR");
  return std::string(source ? source : ".") + "/data/junction_model.yml.gz";
}

Result<sim::SimulationRun> SimulatedFleet(const sim::World& world, uint64_t seed, int robots) {
  sim::SimulationOptions options;
  options.seed = seed;
  options.fleet.tour.num_robots = robots;
  options.fleet.robot.map_id = "junctions";
  options.fleet.robot.start_stamp_ns = 1'000'000'000;
  return sim::SimulateRun(world, options);
}

std::string TypeCounts(const std::vector<core::JunctionType>& types) {
  std::map<std::string, int> counts;
  for (core::JunctionType t : types) ++counts[std::string(core::JunctionTypeName(t))];
  std::string text;
  for (const auto& [name, n] : counts) text += name + " " + std::to_string(n) + "  ";
  return text;
}

// The layer as the daemon runs it, offline, every robot's scans in the fleet's order: what the
// daemon's map should come near (DDS interleaves robots otherwise).
JunctionMapScore OfflineScore(const sim::BuildingOptions& building) {
  JunctionMapScore score;
  auto world = sim::MakeGeneratedWorld(building, sim::LandmarkOptions{.seed = kSeed});
  EXPECT_TRUE(world.ok()) << world.status().ToString();
  if (!world.ok()) return score;
  auto run = SimulatedFleet(*world, kSeed, 3);
  EXPECT_TRUE(run.ok()) << run.status().ToString();
  if (!run.ok()) return score;
  mapping::junctions::JunctionClassifierOptions classifier_options;
  classifier_options.model_path = ModelPath();
  auto classifier = mapping::junctions::CreateJunctionClassifier(classifier_options);
  EXPECT_TRUE(classifier.ok()) << classifier.status().ToString();
  if (!classifier.ok()) return score;
  mapping::junction_layer::JunctionLayer layer({}, classifier->get());
  {
    // Per-scan confusion against the keyframes' true types, corridor scans and room scans apart.
    std::map<std::string, int> confusion;
    for (const sim::RobotRun& robot : run->robots) {
      std::map<uint64_t, const sim::KeyframeTruth*> truth;
      for (const sim::KeyframeTruth& k : robot.keyframes) truth[k.keyframe_id] = &k;
      for (const sim::SimulationEvent& e : robot.events) {
        const core::Scan* scan = e.scan();
        if (!scan) continue;
        const sim::KeyframeTruth* k = truth.at(scan->keyframe_id);
        auto type = (*classifier)->Classify(*scan);
        const bool corridor = world->labels.LabelAt(k->true_pose.translation.head<2>()) == sim::kCorridorLabel;
        ++confusion[std::string(corridor ? "corridor " : "room ") + std::string(core::JunctionTypeName(k->junction)) + "->" +
                    (type.ok() ? std::string(core::JunctionTypeName(*type)) : "?")];
      }
    }
    for (const auto& [key, n] : confusion) std::printf("  %s %d\n", key.c_str(), n);
  }
  auto segmenter = mapping::CreatePlaceSegmenter({});
  mapping::PlaceCategoryGuesser categories;
  layer.SetAdmission([&](const core::KeyframeRef& k) {
    const std::optional<uint64_t> place = segmenter->PlaceOf(k);
    return place && categories.Guess(segmenter->places().at(*place)) == "corridor";
  });
  for (const sim::EventRef& e : sim::FleetOrder(*run)) {
    const sim::SimulationEvent& event = run->robots[e.robot].events[e.event];
    if (const core::Keyframe* k = event.keyframe()) segmenter->AddKeyframe(*k);
    if (const core::DetectionSet* d = event.detections()) segmenter->AddDetections(*d);
    if (const core::LoopClosure* c = event.loop_closure()) segmenter->AddLoopClosure(*c);
    if (const core::Scan* scan = event.scan()) {
      segmenter->AddScan(*scan);
      layer.AddScan(*scan);
    }
  }
  std::vector<JunctionPoint> found;
  std::vector<core::JunctionType> types, truth_types;
  size_t in_corridor = 0;
  for (const auto& [id, j] : layer.junctions()) {
    found.push_back({j.type, j.position});
    types.push_back(j.type);
    in_corridor += world->labels.LabelAt(j.position) == sim::kCorridorLabel ? 1 : 0;
  }
  for (const sim::GeneratedJunction& t : world->junctions) truth_types.push_back(t.type);
  score = Score(*world, found);
  std::printf("offline: %s; %zu in the corridors; %llu scans classified\n  truth: %s\n  found: %s\n",
              eval::JunctionMapSummary(score).c_str(), in_corridor, static_cast<unsigned long long>(layer.classified_scans()),
              TypeCounts(truth_types).c_str(), TypeCounts(types).c_str());
  return score;
}

TEST(FleetJunctionMapping, OfflineLayerOnTheSimulatedFleet) {
  // One order, one map: the figures of the daemon test's comment.
  const JunctionMapScore score = OfflineScore(sim::testing::SmallBuildingOptions(kSeed));
  EXPECT_EQ(score.truth, 9u);
  EXPECT_GE(score.typed, 3u);  // 3 with the model of junction-accuracy (it was 5 with main's)
  EXPECT_LE(score.built, 25u);
}

// placegraph-sim's own building (--seed 1, 60 m x 40 m): printed for the record, loosely held.
TEST(FleetJunctionMapping, OfflineLayerOnTheDefaultGeneratedBuilding) {
  sim::BuildingOptions building;
  building.seed = kSeed;
  const JunctionMapScore score = OfflineScore(building);
  EXPECT_GE(score.matched, score.truth / 4);
  EXPECT_LE(score.built, 4 * score.truth);
}

// The daemon's junctions once the list has not changed for two seconds (the worker maps after
// each commit, so the acknowledgement alone does not mean the layer is final).
std::optional<JsonValue> SettledJunctions(DaemonProcess& daemon, const std::string& map) {
  return SettledListing(daemon, {"junctions", "--map", map, "--json"});
}

// Measured at 02:52 UTC 2026-12-22 with the shipped model of 623f8f4 on the small generated
// building (seed 1, 3 robots, 9 true junctions): offline (above) 21 found, 5 within 1.5 m of a true
// junction, all 5 of the right type; the daemon's map differs only by how DDS interleaves the
// robots. The classifier, on this building's keyframe scans, reads 30 % of straight-corridor scans
// and 90 % of room scans as a junction type: the floors below are the map it allows (at least 2
// of the 9 matched with their type, 5 to 32 found),
// not the targets, and fail on a layer that finds nothing, types wrongly or explodes.
// Through the daemon, four runs (03:00-03:27 UTC): found 24, 23, 22, 19; matched 5, 2, 3, 4, of
// the right type 4, 2, 3, 4: how DDS interleaves the robots moves the clusters of a junction the
// classifier reads 2-5 m before it, and with them which lie within 1.5 m of the true centre.
TEST(FleetJunctionMapping, ThreeRobotsThroughTheDaemonFindTheBuildingsJunctions) {
  auto world = sim::MakeGeneratedWorld(sim::testing::SmallBuildingOptions(kSeed), sim::LandmarkOptions{.seed = kSeed});
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  auto run = SimulatedFleet(*world, kSeed, 3);
  ASSERT_TRUE(run.ok()) << run.status().ToString();
  const std::string dir = process::MakeTempDir("placegraph-fleet-junctions");
  DaemonProcess daemon(dir, process::TestDomain());
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  ASSERT_EQ(daemon.Cli({"map", "create", "junctions"}).exit_code, 0);
  ASSERT_TRUE(PublishFleet(*run, daemon.domain(), transport::Vendor::kFastDds, "junction-test").ok());

  std::optional<JsonValue> listed = SettledJunctions(daemon, "junctions");
  ASSERT_TRUE(listed) << daemon.Log();
  std::vector<JunctionPoint> found;
  std::vector<core::JunctionType> types;
  for (const JsonValue& j : (*listed)["junctions"].array()) {
    const auto type = core::JunctionTypeFromName(j["type"].string());
    ASSERT_TRUE(type && *type != core::JunctionType::kNone) << j["type"].string();
    EXPECT_NE(j["place_id"].number(), 0) << "junction " << j["id"].number() << " lies in a place";
    found.push_back({*type, Eigen::Vector2d(j["x"].number(), j["y"].number())});
    types.push_back(*type);
  }
  const JunctionMapScore score = Score(*world, found);
  std::printf("daemon: %s; %zu corridor edges\n  found: %s\n", eval::JunctionMapSummary(score).c_str(),
              (*listed)["edges"].size(), TypeCounts(types).c_str());
  EXPECT_EQ(score.truth, 9u);
  EXPECT_GE(score.matched, 2u);
  EXPECT_GE(score.typed, 2u);
  EXPECT_GE(score.built, 5u);
  EXPECT_LE(score.built, 32u);
  EXPECT_GT((*listed)["edges"].size(), 0u) << "junctions are linked in the order robots pass them";
  auto maps = daemon.CliJson({"maps"});
  ASSERT_TRUE(maps);
  EXPECT_EQ((*maps)["maps"][0]["junctions"].number(), static_cast<double>(found.size())) << "the maps listing counts them";

  // A restart rebuilds the same junction layer from the file.
  ASSERT_EQ(daemon.Stop(), 0) << daemon.Log();
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  std::optional<JsonValue> rebuilt = SettledJunctions(daemon, "junctions");
  ASSERT_TRUE(rebuilt);
  EXPECT_EQ((*rebuilt)["junctions"].size(), found.size());
  EXPECT_EQ((*rebuilt)["edges"].size(), (*listed)["edges"].size());
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

TEST(FleetJunctionMapping, AModelThatIsNotThereStopsTheDaemonAtStartNamingIt) {
  const std::string dir = process::MakeTempDir("placegraph-junction-model");
  const process::RunResult r = process::Run({process::BinaryPath("service/daemon/placegraphd"), "--db", dir + "/map.db",
                                             "--domain", std::to_string(process::TestDomain()), "--junction-model",
                                             dir + "/missing.yml.gz"},
                                            dir + "/placegraphd", std::chrono::seconds(20));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir + "/missing.yml.gz"), std::string::npos) << r.err;
  process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
