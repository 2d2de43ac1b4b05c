// A restarted placegraphd rebuilds its place map from the file: the places clients were told of
// keep their ids, keyframes and neighbours, and every keyframe keeps its place, with laser scans flowing.
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <variant>

#include <gtest/gtest.h>

#include "client/eval/daemon_mapping.h"
#include "client/eval/eval_run.h"
#include "client/process/child_process.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/world.h"

namespace placegraph::testing {
namespace {

// What a client can see of one place.
using PlaceView = std::tuple<uint64_t /*merged_into*/, uint32_t /*keyframes*/, std::vector<uint64_t> /*neighbours*/,
                             std::string /*category*/>;

std::map<uint64_t, PlaceView> Places(const eval::DaemonMap& map) {
  std::map<uint64_t, PlaceView> out;
  for (const core::PlaceInfo& p : map.places) {
    std::vector<uint64_t> neighbours = p.neighbours;
    std::sort(neighbours.begin(), neighbours.end());
    out[p.place_id] = {p.merged_into_id, p.keyframes, neighbours, p.category};
  }
  return out;
}

// Three robots touring the small generated building (seed 2) for map `map_id`.
Result<eval::EvalRun> SmallBuildingRun(const std::string& map_id) {
  auto world = sim::MakeGeneratedWorld(sim::testing::SmallBuildingOptions(2), sim::LandmarkOptions{.seed = 2});
  if (!world.ok()) return world.status();
  eval::RunOptions run_options;
  run_options.robots = 3;
  run_options.seed = 2;
  run_options.map_id = map_id;
  return eval::SimulateEvalRun(*world, run_options);
}

// The build tree's placegraphd on this test's DDS domain.
eval::DaemonRunOptions TestDaemon() {
  eval::DaemonRunOptions daemon;
  daemon.placegraphd = process::BinaryPath("service/daemon/placegraphd");
  daemon.domain = process::TestDomain();
  return daemon;
}

TEST(DaemonRestart, TheRebuiltPlaceMapIsTheOneClientsSawBefore) {
  auto run = SmallBuildingRun("restart");
  ASSERT_TRUE(run.ok()) << run.status().ToString();
  // The robots send a laser scan with every keyframe: the daemon's segmenter reads doorways from
  // them, so the rebuild must replay them too.
  const size_t keyframe_scans = std::count_if(run->samples.begin(), run->samples.end(), [](const eval::RunSample& s) {
    const auto* scan = std::get_if<core::Scan>(&s);
    return scan != nullptr && scan->keyframe_id != 0;
  });
  ASSERT_EQ(keyframe_scans, run->keyframe_order.size());

  auto maps = eval::MapThroughDaemonAndRestart(*run, TestDaemon());
  ASSERT_TRUE(maps.ok()) << maps.status().ToString();
  ASSERT_GT(maps->before.places.size(), 10u);
  EXPECT_EQ(maps->after.keyframes.size(), maps->before.keyframes.size());
  EXPECT_EQ(Places(maps->after), Places(maps->before));
  EXPECT_EQ(maps->after.map.place_of, maps->before.map.place_of);
}

// The keyframes of each live place.
std::map<uint64_t, std::set<core::KeyframeRef>> KeyframesOfPlaces(const eval::DaemonMap& map) {
  std::map<uint64_t, std::set<core::KeyframeRef>> out;
  for (const auto& [keyframe, place] : map.map.place_of) out[place].insert(keyframe);
  return out;
}

// The partition of the keyframes into places, whatever the places are called.
std::set<std::set<core::KeyframeRef>> Partition(const eval::DaemonMap& map) {
  std::set<std::set<core::KeyframeRef>> out;
  for (auto& [place, keyframes] : KeyframesOfPlaces(map)) out.insert(std::move(keyframes));
  return out;
}

// A new release segments differently: the restarted daemon replays the log into another
// segmenter (merging switched on here), and the ids clients were told of still name the places
// holding their keyframes, those it joined announced as merged; no id is given to something it
// did not name.
TEST(DaemonRestart, AnotherSegmenterKeepsThePlaceIdsClientsKnow) {
  auto run = SmallBuildingRun("upgrade");
  ASSERT_TRUE(run.ok()) << run.status().ToString();
  eval::DaemonRunOptions daemon = TestDaemon();
  daemon.ablation = mapping::st360::Ablation::kNoMerging;  // the first daemon merges nothing, the restarted one culls
  daemon.restart_ablation = mapping::st360::Ablation::kNone;
  auto maps = eval::MapThroughDaemonAndRestart(*run, daemon);
  ASSERT_TRUE(maps.ok()) << maps.status().ToString();
  ASSERT_NE(Partition(maps->after), Partition(maps->before)) << "the other segmenter made the same places";

  std::map<uint64_t, uint64_t> merged_into;
  for (const core::PlaceInfo& p : maps->after.places) merged_into[p.place_id] = p.merged_into_id;
  const auto resolve = [&](uint64_t id) {
    for (int hops = 0; hops < 1000 && merged_into.count(id) && merged_into[id] != 0; ++hops) id = merged_into[id];
    return id;
  };
  const auto before = KeyframesOfPlaces(maps->before);
  const auto after = KeyframesOfPlaces(maps->after);
  for (const auto& [id, keyframes] : before) {
    const uint64_t now = resolve(id);
    ASSERT_TRUE(after.count(now)) << "place " << id << " names no live place after the restart";
    const auto& held = after.at(now);
    const bool shares = std::any_of(keyframes.begin(), keyframes.end(), [&](const auto& k) { return held.count(k); });
    EXPECT_TRUE(shares) << "place " << id << " now names place " << now << ", which holds none of its keyframes";
  }
  // Clients hear of it: every id live before and merged now has its merged event, naming the same
  // place.
  std::map<uint64_t, uint64_t> announced;  // place -> merged into
  for (const core::MapEvent& e : maps->events_after) {
    if (e.entity == core::EntityKind::kPlace && e.kind == core::EventKind::kMerged) announced[e.entity_id] = e.merged_into_id;
  }
  size_t retired = 0;
  for (const auto& [id, keyframes] : before) {
    if (merged_into[id] == 0) continue;
    ++retired;
    ASSERT_TRUE(announced.count(id)) << "place " << id << " was merged by the rebuild without an event";
    EXPECT_EQ(announced[id], merged_into[id]);
  }
  EXPECT_GT(retired, 0u) << "the other segmenter joined no places (the check above proves nothing)";
  // And of every edge the rebuild keeps, by the id it is stored under.
  std::set<uint64_t> edges_announced;
  for (const core::MapEvent& e : maps->events_after) {
    const bool kept = e.kind == core::EventKind::kCreated || e.kind == core::EventKind::kUpdated;
    if (e.entity == core::EntityKind::kEdge && kept) edges_announced.insert(e.entity_id);
  }
  EXPECT_GE(edges_announced.size(), maps->after.map.edges.size());
  for (const auto& [id, keyframes] : after) {
    if (!before.count(id)) continue;
    const auto& was = before.at(id);
    const bool shares = std::any_of(keyframes.begin(), keyframes.end(), [&](const auto& k) { return was.count(k); });
    EXPECT_TRUE(shares) << "id " << id << " was given to a place holding none of its keyframes";
  }
}

}  // namespace
}  // namespace placegraph::testing
