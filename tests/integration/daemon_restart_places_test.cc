// A restarted placegraphd rebuilds its place map from the file: the places clients were told of
// keep their ids, keyframes and neighbours, and every keyframe keeps its place, with laser scans flowing.
#include <algorithm>
#include <map>
#include <string>
#include <tuple>
#include <variant>

#include <gtest/gtest.h>

#include "client/eval/daemon_mapping.h"
#include "client/eval/eval_run.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/world.h"
#include "tests/testing/child_process.h"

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

TEST(DaemonRestart, TheRebuiltPlaceMapIsTheOneClientsSawBefore) {
  auto world = sim::MakeGeneratedWorld(sim::testing::SmallBuildingOptions(2), sim::LandmarkOptions{.seed = 2});
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  eval::RunOptions run_options;
  run_options.robots = 3;
  run_options.seed = 2;
  run_options.map_id = "restart";
  auto run = eval::SimulateEvalRun(*world, run_options);
  ASSERT_TRUE(run.ok()) << run.status().ToString();
  // The robots send a laser scan with every keyframe: the daemon's segmenter reads doorways from
  // them, so the rebuild must replay them too.
  const size_t keyframe_scans = std::count_if(run->samples.begin(), run->samples.end(), [](const eval::RunSample& s) {
    const auto* scan = std::get_if<core::Scan>(&s);
    return scan != nullptr && scan->keyframe_id != 0;
  });
  ASSERT_EQ(keyframe_scans, run->keyframe_order.size());

  eval::DaemonRunOptions daemon;
  daemon.placegraphd = BinaryPath("service/daemon/placegraphd");
  daemon.domain = TestDomain();
  auto maps = eval::MapThroughDaemonAndRestart(*run, daemon);
  ASSERT_TRUE(maps.ok()) << maps.status().ToString();
  ASSERT_GT(maps->before.places.size(), 10u);
  EXPECT_EQ(maps->after.keyframes.size(), maps->before.keyframes.size());
  EXPECT_EQ(Places(maps->after), Places(maps->before));
  EXPECT_EQ(maps->after.map.place_of, maps->before.map.place_of);
}

}  // namespace
}  // namespace placegraph::testing
