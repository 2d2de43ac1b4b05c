// `placegraph route` through a real placegraphd on each DDS vendor: simulated robots map a generated
// building, then routes between its places, to a category and from a pose come back walkable (each
// step an edge of the map) with readable directions, and bad requests get their error.
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/simulation_run.h"
#include "client/sim/world.h"
#include "tests/integration/publish_fleet.h"
#include "tests/integration/settled_places.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

constexpr uint64_t kSeed = 1;
constexpr char kMap[] = "routes";

class RouteDaemon : public ::testing::TestWithParam<std::string> {};

TEST_P(RouteDaemon, RoutesOnAMappedBuilding) {
  const std::string vendor = GetParam();
  auto world = sim::MakeGeneratedWorld(sim::testing::SmallBuildingOptions(kSeed), sim::LandmarkOptions{.seed = kSeed});
  ASSERT_TRUE(world.ok()) << world.status().ToString();
  sim::SimulationOptions options;
  options.seed = kSeed;
  options.fleet.tour.num_robots = 2;
  options.fleet.robot.map_id = kMap;
  options.fleet.robot.start_stamp_ns = 1'000'000'000;
  auto run = sim::SimulateRun(*world, options);
  ASSERT_TRUE(run.ok()) << run.status().ToString();

  const std::string dir = process::MakeTempDir("placegraph-route-" + vendor);
  DaemonProcess daemon(dir, process::TestDomain(), {"--dds", vendor});
  daemon.SetCliVendor(vendor);
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  ASSERT_EQ(daemon.Cli({"map", "create", kMap}).exit_code, 0);
  ASSERT_TRUE(PublishFleet(*run, daemon.domain(),
                           vendor == "cyclonedds" ? transport::Vendor::kCycloneDds : transport::Vendor::kFastDds,
                           "route-test")
                  .ok());
  std::optional<JsonValue> places = SettledPlaces(daemon, kMap);
  ASSERT_TRUE(places) << daemon.Log();

  // The live places, their neighbours and categories, as `placegraph places` lists them.
  std::map<uint64_t, std::set<uint64_t>> neighbours;
  std::map<uint64_t, std::string> category;
  std::map<uint64_t, std::pair<double, double>> centroid;
  for (const JsonValue& p : (*places)["places"].array()) {
    if (p["merged_into"].number() != 0) continue;
    const auto id = static_cast<uint64_t>(p["place_id"].number());
    for (const JsonValue& n : p["neighbours"].array()) neighbours[id].insert(static_cast<uint64_t>(n.number()));
    category[id] = p["category"].string();
    centroid[id] = {p["centroid_x"].number(), p["centroid_y"].number()};
  }
  ASSERT_GE(neighbours.size(), 3u);
  // The two places farthest apart by id that are both linked: a route across the building.
  const uint64_t first = neighbours.begin()->first;
  uint64_t last = first;
  for (const auto& [id, n] : neighbours) {
    if (!n.empty()) last = id;
  }
  ASSERT_NE(first, last);

  auto route = daemon.CliJson({"route", "--map", kMap, "--from", "place:" + std::to_string(first), "--to",
                               std::to_string(last)});
  ASSERT_TRUE(route) << daemon.Log();
  const auto& nodes = (*route)["nodes"].array();
  ASSERT_GE(nodes.size(), 2u);
  EXPECT_EQ(nodes.front().string(), "place:" + std::to_string(first));
  EXPECT_EQ(nodes.back().string(), "place:" + std::to_string(last));
  double total = 0;
  const auto& steps = (*route)["steps"].array();
  for (size_t i = 0; i < steps.size(); ++i) {
    total += steps[i]["length_m"].number();
    EXPECT_FALSE(steps[i]["instruction"].string().empty());
    if (i == 0) continue;
    // Each step is an edge of the map: place to place over a place edge, or a junction's own links.
    const std::string a = steps[i - 1]["node"].string(), b = steps[i]["node"].string();
    if (a.starts_with("place:") && b.starts_with("place:")) {
      const uint64_t pa = std::stoull(a.substr(6)), pb = std::stoull(b.substr(6));
      EXPECT_TRUE(neighbours[pa].count(pb)) << a << " -> " << b << " is no place edge";
    }
    EXPECT_NE(steps[i]["edge_id"].number(), 0);
  }
  EXPECT_NEAR((*route)["length_m"].number(), total, 1e-6);
  EXPECT_EQ(steps.front()["instruction"].string().rfind("start at ", 0), 0u);
  EXPECT_NE(steps.back()["instruction"].string().find(" m to "), std::string::npos) << steps.back()["instruction"].string();
  const process::RunResult table = daemon.Cli({"route", "--map", kMap, "--from", std::to_string(first), "--to", std::to_string(last)});
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("DIRECTIONS"), std::string::npos) << table.out;
  std::printf("%s route place:%llu -> place:%llu:\n%s", vendor.c_str(), static_cast<unsigned long long>(first),
              static_cast<unsigned long long>(last), table.out.c_str());

  // To a category some place has: the route ends at a place of it.
  std::string wanted;
  for (const auto& [id, c] : category) {
    if (!c.empty() && id != first) wanted = c;
  }
  if (!wanted.empty()) {
    auto to_category = daemon.CliJson({"route", "--map", kMap, "--from", std::to_string(first), "--to", "category:" + wanted});
    ASSERT_TRUE(to_category) << daemon.Log();
    const std::string end = (*to_category)["nodes"].array().back().string();
    EXPECT_EQ(category[std::stoull(end.substr(6))], wanted) << end;
  }
  // From a pose at a place's centroid: starts there (or at a junction beside it).
  const auto [cx, cy] = centroid[last];
  auto from_pose = daemon.CliJson({"route", "--map", kMap, "--from", std::to_string(cx) + "," + std::to_string(cy), "--to",
                                   std::to_string(first)});
  ASSERT_TRUE(from_pose) << daemon.Log();
  const std::string start = (*from_pose)["nodes"].array().front().string();
  EXPECT_TRUE(start == "place:" + std::to_string(last) || start.starts_with("junction:")) << start;

  // Errors a user can act on.
  process::RunResult r = daemon.Cli({"route", "--map", kMap, "--from", std::to_string(first), "--to", "place:999999"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown node place:999999"), std::string::npos) << r.err;
  r = daemon.Cli({"route", "--map", "cellar", "--from", "1", "--to", "2"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown map 'cellar'"), std::string::npos) << r.err;
  // By localizability: a route as long as the shortest or longer, and never cheaper than it is long.
  auto localizable = daemon.CliJson({"route", "--map", kMap, "--from", std::to_string(first), "--to",
                                     std::to_string(last), "--cost", "localizable"});
  ASSERT_TRUE(localizable) << daemon.Log();
  EXPECT_GE((*localizable)["length_m"].number(), (*route)["length_m"].number() - 1e-6);
  EXPECT_GE((*localizable)["cost"].number(), (*localizable)["length_m"].number() - 1e-6);
  r = daemon.Cli({"route", "--map", kMap, "--from", "5000,5000", "--to", std::to_string(last)});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no place or junction within"), std::string::npos) << r.err;
  r = daemon.Cli({"route", "--map", kMap, "--from", std::to_string(first), "--to", "category:ballroom"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no place of category 'ballroom'"), std::string::npos) << r.err;

  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

INSTANTIATE_TEST_SUITE_P(BothVendors, RouteDaemon, ::testing::Values("fastdds", "cyclonedds"));

}  // namespace
}  // namespace placegraph::testing
