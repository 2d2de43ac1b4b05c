// Robots' edge state reports (placegraph/v1/edge_states) through a real placegraphd on each DDS
// vendor: a map with a prior junction layer (placegraph import-grid of a generated building); a
// robot reports one of its corridors blocked, `placegraph edge list` shows it blocked by that
// robot, a map event announces it and routes avoid it; it reports it open again; reports naming
// an unknown edge or holding a bad reason are rejected by reason and counted, and change nothing.
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/client.h"
#include "client/process/child_process.h"
#include "tests/integration/listed_edge.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

constexpr char kMap[] = "reported";
using namespace std::chrono_literals;

std::optional<JsonValue> Listed(DaemonProcess& daemon, uint64_t edge) { return ListedEdge(daemon, kMap, edge); }

// Polls `done` every 100 ms for up to 10 s.
template <typename F>
bool Eventually(F done) {
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(100ms);
  }
  return done();
}

class EdgeStatesDaemon : public ::testing::TestWithParam<std::string> {};

TEST_P(EdgeStatesDaemon, ARobotBlocksAndOpensAPriorCorridorAndBadReportsAreRejected) {
  const std::string vendor = GetParam();
  const transport::Vendor client_vendor = vendor == "cyclonedds" ? transport::Vendor::kCycloneDds : transport::Vendor::kFastDds;
  const std::string dir = process::MakeTempDir("placegraph-edge-states-" + vendor);
  const Result<std::string> written = WriteGeneratedBuildingYaml(dir, 7);
  ASSERT_TRUE(written.ok()) << written.status().ToString();
  const std::string& yaml = *written;
  DaemonProcess daemon(dir, process::TestDomain(vendor == "cyclonedds" ? 1 : 0), {"--dds", vendor});
  daemon.SetCliVendor(vendor);
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  ASSERT_TRUE(daemon.CliJson({"import-grid", "--map", kMap, yaml})) << daemon.Log();
  auto layer = daemon.CliJson({"junctions", "--map", kMap});
  ASSERT_TRUE(layer) << daemon.Log();
  ASSERT_GE((*layer)["edges"].size(), 3u);
  // A corridor the route between its ends takes (a tie with a way around it is possible).
  uint64_t edge = 0;
  std::vector<std::string> route_args;
  const auto uses_edge = [&]() -> std::optional<bool> {
    const process::RunResult routed = daemon.Cli(route_args);
    if (routed.exit_code != 0) {
      if (routed.err.find("avoiding blocked edges") != std::string::npos) return false;
      return std::nullopt;
    }
    auto json = JsonValue::Parse(routed.out);
    if (!json) return std::nullopt;
    for (const JsonValue& step : (*json)["steps"].array()) {
      if (static_cast<uint64_t>(step["edge_id"].number()) == edge) return true;
    }
    return false;
  };
  for (const JsonValue& corridor : (*layer)["edges"].array()) {
    edge = static_cast<uint64_t>(corridor["id"].number());
    route_args = {"route", "--map", kMap, "--from",
                  "junction:" + std::to_string(static_cast<uint64_t>(corridor["from"].number())), "--to",
                  "junction:" + std::to_string(static_cast<uint64_t>(corridor["to"].number())), "--json"};
    if (uses_edge() == std::optional(true)) break;
  }
  ASSERT_EQ(uses_edge(), std::optional(true)) << "no route between a corridor's ends takes it";

  ClientOptions options;
  options.vendor = client_vendor;
  options.domain_id = daemon.domain();
  options.require_loopback = true;
  auto robot = Client::Create(options);
  ASSERT_TRUE(robot.ok()) << robot.status().ToString();
  std::mutex mutex;
  std::vector<std::string> announced;
  ASSERT_TRUE((*robot)
                  ->OnMapEvent([&](const core::MapEvent& e) {
                    if (e.map_id != kMap || e.entity != core::EntityKind::kEdge || e.entity_id != edge) return;
                    std::lock_guard<std::mutex> lock(mutex);
                    announced.push_back(e.detail);
                  })
                  .ok());
  const auto announced_with = [&](const std::string& text) {
    std::lock_guard<std::mutex> lock(mutex);
    for (const std::string& d : announced) {
      if (d.find(text) != std::string::npos) return true;
    }
    return false;
  };

  ASSERT_TRUE((*robot)->PublishEdgeState({kMap, "robot-a", edge, true, "pallet in the corridor", 1'000}).ok());
  ASSERT_TRUE(Eventually([&] {
    auto listed = Listed(daemon, edge);
    return listed && (*listed)["blocked"].boolean();
  })) << daemon.Log();
  auto listed = Listed(daemon, edge);
  ASSERT_TRUE(listed);
  EXPECT_EQ((*listed)["changed_by"].string(), "robot-a");
  EXPECT_EQ((*listed)["reason"].string(), "pallet in the corridor");
  EXPECT_TRUE(Eventually([&] { return announced_with("blocked by robot-a: pallet in the corridor"); }));
  EXPECT_EQ(uses_edge(), std::optional(false)) << "routes avoid the reported edge";

  ASSERT_TRUE((*robot)->PublishEdgeState({kMap, "robot-a", edge, false, "cleared", 2'000}).ok());
  ASSERT_TRUE(Eventually([&] {
    auto l = Listed(daemon, edge);
    return l && !(*l)["blocked"].boolean();
  })) << daemon.Log();
  EXPECT_TRUE(Eventually([&] { return announced_with("open by robot-a"); }));
  EXPECT_EQ(uses_edge(), std::optional(true));

  // Refused: an edge the map does not hold, a reason with a line break. Each is rejected with its
  // reason, counted in `placegraph status`, and stores nothing.
  ASSERT_TRUE((*robot)->PublishEdgeState({kMap, "robot-b", 999999, true, "", 3'000}).ok());
  ASSERT_TRUE((*robot)->PublishEdgeState({kMap, "robot-b", edge, true, "two\nlines", 4'000}).ok());
  const auto rejected = [&](core::RejectReason reason) {
    for (const core::Reject& r : (*robot)->Rejects()) {
      if (r.robot_id == "robot-b" && r.kind == core::SampleKind::kEdgeState && r.reason == reason) return true;
    }
    return false;
  };
  EXPECT_TRUE(Eventually([&] { return rejected(core::RejectReason::kUnknownEdge); }));
  EXPECT_TRUE(Eventually([&] { return rejected(core::RejectReason::kBadValue); }));
  auto status = daemon.CliJson({"status", "--json"});
  ASSERT_TRUE(status) << daemon.Log();
  int counted = 0;
  for (const JsonValue& c : (*status)["reject_counts"].array()) {
    if (c["robot_id"].string() == "robot-b" &&
        (c["reason"].string() == "unknown_edge" || c["reason"].string() == "bad_value")) {
      counted += static_cast<int>(c["count"].number());
    }
  }
  EXPECT_EQ(counted, 2);
  listed = Listed(daemon, edge);
  ASSERT_TRUE(listed);
  EXPECT_FALSE((*listed)["blocked"].boolean()) << "a refused report changes nothing";
  EXPECT_EQ((*listed)["changed_by"].string(), "robot-a");

  robot->reset();
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

INSTANTIATE_TEST_SUITE_P(BothVendors, EdgeStatesDaemon, ::testing::Values("fastdds", "cyclonedds"));

}  // namespace
}  // namespace placegraph::testing
