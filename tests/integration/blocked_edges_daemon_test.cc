// `placegraph edge` through a real placegraphd (Fast DDS): simulated robots map a generated
// building; an edge on a route is blocked by the CLI and the route goes around it (or finds none);
// the block survives a daemon restart; a second fleet driving the building again reopens it, which
// a map event announces; a restriction holds for its robot only.
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/simulation_run.h"
#include "client/sim/world.h"
#include "tests/integration/listed_edge.h"
#include "tests/integration/publish_fleet.h"
#include "tests/integration/settled_places.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

constexpr char kMap[] = "edges";

// The same tours driven again by robots of other names (loop closures left out: they name the
// first fleet's keyframes).
sim::SimulationRun DrivenAgain(const sim::SimulationRun& run) {
  sim::SimulationRun again;
  for (const sim::RobotRun& robot : run.robots) {
    sim::RobotRun r;
    r.robot_id = robot.robot_id + "-again";
    for (sim::SimulationEvent e : robot.events) {
      if (e.loop_closure()) continue;
      std::visit([&](auto& m) { m.robot_id = r.robot_id; }, e.message);
      r.events.push_back(std::move(e));
    }
    again.robots.push_back(std::move(r));
  }
  return again;
}

std::vector<uint64_t> RouteEdges(const JsonValue& route) {
  std::vector<uint64_t> out;
  const auto& steps = route["steps"].array();
  for (size_t i = 1; i < steps.size(); ++i) out.push_back(static_cast<uint64_t>(steps[i]["edge_id"].number()));
  return out;
}

std::optional<JsonValue> Listed(DaemonProcess& daemon, uint64_t edge) { return ListedEdge(daemon, kMap, edge); }

TEST(BlockedEdgesDaemon, BlockRestartReopenAndRestrict) {
  constexpr uint64_t kSeed = 1;
  auto run = SmallBuildingFleetRun(kSeed, kMap, 2);
  ASSERT_TRUE(run.ok()) << run.status().ToString();

  const std::string dir = process::MakeTempDir("placegraph-blocked-edges");
  DaemonProcess daemon(dir, process::TestDomain());
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  ASSERT_EQ(daemon.Cli({"map", "create", kMap}).exit_code, 0);
  ASSERT_TRUE(PublishFleet(*run, daemon.domain(), transport::Vendor::kFastDds, "edges-test").ok());
  std::optional<JsonValue> places = SettledPlaces(daemon, kMap);
  ASSERT_TRUE(places) << daemon.Log();
  std::set<uint64_t> linked;
  for (const JsonValue& p : (*places)["places"].array()) {
    if (p["merged_into"].number() == 0 && !p["neighbours"].array().empty()) {
      linked.insert(static_cast<uint64_t>(p["place_id"].number()));
    }
  }
  ASSERT_GE(linked.size(), 3u);
  const std::string from = std::to_string(*linked.begin()), to = std::to_string(*linked.rbegin());
  const std::vector<std::string> route_args = {"route", "--map", kMap, "--from", from, "--to", to, "--json"};
  auto route = daemon.CliJson(route_args);
  ASSERT_TRUE(route) << daemon.Log();
  const std::vector<uint64_t> edges = RouteEdges(*route);
  ASSERT_FALSE(edges.empty());
  const uint64_t blocked = edges.front();
  const std::string blocked_text = std::to_string(blocked);

  // Errors name what is wrong and store nothing.
  process::RunResult r = daemon.Cli({"edge", "block", "999999999", "--map", kMap});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("has no edge 999999999"), std::string::npos) << r.err;
  r = daemon.Cli({"edge", "block", blocked_text, "--map", "cellar"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown map 'cellar'"), std::string::npos) << r.err;

  // Block it: the route no longer uses it (around it, or no route at all).
  r = daemon.Cli({"edge", "block", blocked_text, "--map", kMap, "--reason", "pallet in the corridor"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto avoiding = [&](DaemonProcess& d) {
    const process::RunResult routed = d.Cli(route_args);
    if (routed.exit_code != 0) return routed.err.find("avoiding blocked edges") != std::string::npos;
    auto json = JsonValue::Parse(routed.out);
    if (!json) return false;
    for (uint64_t e : RouteEdges(*json)) {
      if (e == blocked) return false;
    }
    return true;
  };
  EXPECT_TRUE(avoiding(daemon));
  auto listed = Listed(daemon, blocked);
  ASSERT_TRUE(listed);
  EXPECT_TRUE((*listed)["blocked"].boolean());
  EXPECT_EQ((*listed)["reason"].string(), "pallet in the corridor");

  // A restart keeps it blocked.
  ASSERT_EQ(daemon.Stop(), 0) << daemon.Log();
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  EXPECT_TRUE(avoiding(daemon));
  listed = Listed(daemon, blocked);
  ASSERT_TRUE(listed);
  EXPECT_TRUE((*listed)["blocked"].boolean());

  // A restriction: only its robot is routed around the edge.
  const uint64_t restricted = edges.back();
  ASSERT_EQ(daemon.Cli({"edge", "open", blocked_text, "--map", kMap}).exit_code, 0);
  ASSERT_EQ(daemon.Cli({"edge", "restrict", std::to_string(restricted), "--map", kMap, "--robot", "tall-bot", "--reason",
                        "low door"})
                .exit_code,
            0);
  auto plain = daemon.CliJson(route_args);
  ASSERT_TRUE(plain) << daemon.Log();
  EXPECT_EQ(RouteEdges(*plain), edges) << "a restriction of another robot changes nothing";
  std::vector<std::string> tall_args = route_args;
  tall_args.insert(tall_args.end(), {"--robot", "tall-bot"});
  const process::RunResult tall = daemon.Cli(tall_args);
  if (tall.exit_code == 0) {
    auto json = JsonValue::Parse(tall.out);
    ASSERT_TRUE(json);
    for (uint64_t e : RouteEdges(*json)) EXPECT_NE(e, restricted);
  } else {
    EXPECT_NE(tall.err.find("no route"), std::string::npos) << tall.err;
  }
  ASSERT_EQ(daemon.Cli({"edge", "block", blocked_text, "--map", kMap, "--reason", "wet floor"}).exit_code, 0);

  // A second fleet drives the building: a robot traversing the blocked edge reopens it.
  ClientOptions listen;
  listen.domain_id = daemon.domain();
  listen.require_loopback = true;
  auto listener = Client::Create(listen);
  ASSERT_TRUE(listener.ok()) << listener.status().ToString();
  std::mutex mutex;
  std::vector<std::string> reopened;
  ASSERT_TRUE((*listener)
                  ->OnMapEvent([&](const core::MapEvent& e) {
                    if (e.map_id == kMap && e.entity == core::EntityKind::kEdge && e.entity_id == blocked &&
                        e.detail.find("traversed by a robot") != std::string::npos) {
                      std::lock_guard<std::mutex> lock(mutex);
                      reopened.push_back(e.detail);
                    }
                  })
                  .ok());
  ASSERT_TRUE(PublishFleet(DrivenAgain(*run), daemon.domain(), transport::Vendor::kFastDds, "edges-again").ok());
  ASSERT_TRUE(SettledPlaces(daemon, kMap)) << daemon.Log();
  listed = Listed(daemon, blocked);
  ASSERT_TRUE(listed);
  EXPECT_FALSE((*listed)["blocked"].boolean()) << "the second fleet did not reopen edge " << blocked;
  EXPECT_EQ((*listed)["changed_by"].string(), "traversal");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      if (!reopened.empty()) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_FALSE(reopened.empty()) << "no map event reopened edge " << blocked;
    if (!reopened.empty()) std::printf("map event: %s\n", reopened.front().c_str());
  }
  auto after = daemon.CliJson(route_args);
  ASSERT_TRUE(after) << daemon.Log();
  EXPECT_TRUE(after->has("nodes"));

  listener->reset();
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
