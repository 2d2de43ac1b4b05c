// Traversal times through the real daemon (Fast DDS): simulated robots (0.5 m/s, slower than the
// route service's nominal 0.8 m/s) drive a generated building; `placegraph edge list` shows the
// corridor edges' timed traversals at the fleet's speed, a restart's rebuild does not count them
// again, and `placegraph route --cost time` costs the timed edges their learned mean.
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "client/process/child_process.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/simulation_run.h"
#include "client/sim/world.h"
#include "service/core/junction_graph.h"
#include "tests/integration/publish_fleet.h"
#include "tests/integration/settled_listing.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

constexpr char kMap[] = "timed";
constexpr double kNominalSpeedMps = 0.8;  // the route service's default for an untimed edge

struct Timed {
  std::string from, to;
  double length_m = 0;
  double mean_s = 0;
  uint64_t count = 0;
};

// The corridor edges `edge list` shows with timed traversals, by edge id.
std::map<uint64_t, Timed> TimedCorridorEdges(const JsonValue& list) {
  std::map<uint64_t, Timed> out;
  for (const JsonValue& e : list["edges"].array()) {
    const auto id = static_cast<uint64_t>(e["edge_id"].number());
    if (id < core::kCorridorEdgeIdBase || id >= core::kMembershipEdgeIdBase || e["timed_traversals"].number() == 0) {
      continue;
    }
    EXPECT_LE(e["timed_traversals"].number(), e["traversals"].number()) << "edge " << id;
    out[id] = {e["from"].string(), e["to"].string(), e["length_m"].number(), e["mean_s"].number(),
               static_cast<uint64_t>(e["timed_traversals"].number())};
  }
  return out;
}

TEST(TraversalTimesDaemon, CorridorEdgesAreTimedOnceAndTimeRoutesUseTheLearnedMean) {
  constexpr uint64_t kSeed = 1;
  auto run = SmallBuildingFleetRun(kSeed, kMap, 2);
  ASSERT_TRUE(run.ok()) << run.status().ToString();

  const std::string dir = process::MakeTempDir("placegraph-traversal-times");
  DaemonProcess daemon(dir, process::TestDomain());
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  ASSERT_EQ(daemon.Cli({"map", "create", kMap}).exit_code, 0);
  ASSERT_TRUE(PublishFleet(*run, daemon.domain(), transport::Vendor::kFastDds, "times-test").ok());
  const std::vector<std::string> list_args = {"edge", "list", "--map", kMap, "--json"};
  std::optional<JsonValue> list = SettledListing(daemon, list_args);
  ASSERT_TRUE(list) << daemon.Log();
  const std::map<uint64_t, Timed> timed = TimedCorridorEdges(*list);
  ASSERT_GE(timed.size(), 3u) << "the fleet's corridor edges are timed";
  std::vector<double> speeds;
  for (const auto& [id, t] : timed) {
    EXPECT_GT(t.mean_s, 0) << "edge " << id;
    speeds.push_back(t.length_m / t.mean_s);
  }
  std::sort(speeds.begin(), speeds.end());
  const double median_speed = speeds[speeds.size() / 2];
  std::printf("%zu timed corridor edges; median speed along them %.2f m/s (the simulator drives 0.5 m/s and turns "
              "at 45 deg/s)\n",
              timed.size(), median_speed);
  EXPECT_GT(median_speed, 0.2);
  EXPECT_LE(median_speed, 0.5 + 1e-6) << "no faster than the robots drive";

  // Routes by time between the ends of timed edges, most driven first: every step costs its edge's
  // learned mean when timed, its length at the nominal speed when not. The first route that takes
  // a timed edge is slower than nominal. (A route may go round a timed edge: through the place both
  // ends belong to, or a longer untimed corridor, when that is quicker than the fleet drove it.)
  std::vector<std::pair<uint64_t, Timed>> by_count(timed.begin(), timed.end());
  std::stable_sort(by_count.begin(), by_count.end(),
                   [](const auto& a, const auto& b) { return a.second.count > b.second.count; });
  bool uses_timed = false;
  for (size_t r = 0; r < by_count.size() && r < 8 && !uses_timed; ++r) {
    const Timed& ends = by_count[r].second;
    auto route = daemon.CliJson({"route", "--map", kMap, "--from", ends.from, "--to", ends.to, "--cost", "time"});
    ASSERT_TRUE(route) << daemon.Log();
    EXPECT_EQ((*route)["cost_unit"].string(), "s");
    double expected_s = 0;
    const auto& steps = (*route)["steps"].array();
    for (size_t i = 1; i < steps.size(); ++i) {
      auto it = timed.find(static_cast<uint64_t>(steps[i]["edge_id"].number()));
      uses_timed = uses_timed || it != timed.end();
      expected_s += it != timed.end() ? it->second.mean_s : steps[i]["length_m"].number() / kNominalSpeedMps;
    }
    EXPECT_NEAR((*route)["cost"].number(), expected_s, 1e-3 * expected_s + 1e-3) << ends.from << " -> " << ends.to;
    if (uses_timed) {
      EXPECT_GT((*route)["cost"].number(), (*route)["length_m"].number() / kNominalSpeedMps)
          << "the fleet is slower than nominal on the edges it timed";
    }
  }
  EXPECT_TRUE(uses_timed) << "no route by time between the ends of the 8 most driven timed edges takes a timed edge";

  // A restart rebuilds the layer from the mapping log: the same times, not twice as many.
  ASSERT_EQ(daemon.Stop(), 0) << daemon.Log();
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  std::optional<JsonValue> again = SettledListing(daemon, list_args);
  ASSERT_TRUE(again) << daemon.Log();
  const std::map<uint64_t, Timed> rebuilt = TimedCorridorEdges(*again);
  ASSERT_EQ(rebuilt.size(), timed.size());
  for (const auto& [id, t] : timed) {
    ASSERT_TRUE(rebuilt.count(id)) << "edge " << id;
    EXPECT_EQ(rebuilt.at(id).count, t.count) << "edge " << id;
    EXPECT_NEAR(rebuilt.at(id).mean_s, t.mean_s, 1e-6) << "edge " << id;
  }
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
