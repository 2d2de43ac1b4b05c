// placegraph-sim --block-edge-after against a real placegraphd: a simulated robot reports a prior
// corridor blocked once it has published a keyframe, and `placegraph edge list` shows it blocked by
// that robot with the reason; a report naming an edge the map lacks is rejected and counted; a
// malformed flag is a usage error. The daemon runs --no-mapping, so no traversal reopens the edge.
#include <chrono>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "client/process/child_process.h"
#include "tests/integration/listed_edge.h"
#include "tests/testing/daemon_process.h"
#include "tests/testing/json_value.h"

namespace placegraph::testing {
namespace {

constexpr char kMap[] = "barred";
using namespace std::chrono_literals;

std::optional<JsonValue> Listed(DaemonProcess& daemon, uint64_t edge) { return ListedEdge(daemon, kMap, edge); }

int UnknownEdgeRejects(DaemonProcess& daemon) {
  auto status = daemon.CliJson({"status", "--json"});
  if (!status) return -1;
  int counted = 0;
  for (const JsonValue& c : (*status)["reject_counts"].array()) {
    if (c["robot_id"].string() == "robot-1" && c["reason"].string() == "unknown_edge") {
      counted += static_cast<int>(c["count"].number());
    }
  }
  return counted;
}

TEST(SimEdgeBlock, ASimulatedRobotReportsAPriorCorridorBlockedAfterAKeyframe) {
  const std::string dir = process::MakeTempDir("placegraph-sim-edge-block");
  const Result<std::string> written = WriteGeneratedBuildingYaml(dir, 7);
  ASSERT_TRUE(written.ok()) << written.status().ToString();
  const std::string& yaml = *written;
  DaemonProcess daemon(dir, process::TestDomain(), {"--no-mapping"});
  ASSERT_TRUE(daemon.Start()) << daemon.Log();
  ASSERT_TRUE(daemon.CliJson({"import-grid", "--map", kMap, yaml})) << daemon.Log();
  auto layer = daemon.CliJson({"junctions", "--map", kMap});
  ASSERT_TRUE(layer) << daemon.Log();
  ASSERT_GE((*layer)["edges"].size(), 1u);
  const uint64_t edge = static_cast<uint64_t>((*layer)["edges"][0]["id"].number());
  auto before = Listed(daemon, edge);  // edge list shows the edges with a state: none yet
  EXPECT_FALSE(before && (*before)["blocked"].boolean());

  const auto sim = [&](const std::string& block) {
    return process::Run({process::BinaryPath("client/sim/placegraph-sim"), "--world", yaml, "--robots", "1", "--seed", "3",
                         "--map", kMap, "--domain", std::to_string(daemon.domain()), "--block-edge-after", block,
                         "--block-reason", "door shut", "--ack-timeout-s", "60"},
                        dir + "/sim", std::chrono::seconds(120));
  };
  const process::RunResult reported = sim("5:" + std::to_string(edge));
  ASSERT_EQ(reported.exit_code, 0) << reported.out << reported.err;
  EXPECT_NE(reported.out.find("robot-1 reported edge " + std::to_string(edge) + " blocked after keyframe 5"),
            std::string::npos)
      << reported.out;
  // The sim waited for delivery before exiting; the daemon applies the report on its own thread.
  std::optional<JsonValue> listed;
  for (int i = 0; i < 100; ++i) {
    listed = Listed(daemon, edge);
    if (listed && (*listed)["blocked"].boolean()) break;
    std::this_thread::sleep_for(100ms);
  }
  ASSERT_TRUE(listed) << daemon.Log();
  EXPECT_TRUE((*listed)["blocked"].boolean()) << daemon.Log();
  EXPECT_EQ((*listed)["changed_by"].string(), "robot-1");
  EXPECT_EQ((*listed)["reason"].string(), "door shut");

  // An edge the map lacks: delivered, refused by the daemon as unknown_edge, counted, nothing stored.
  const int rejects_before = UnknownEdgeRejects(daemon);
  ASSERT_GE(rejects_before, 0);
  const process::RunResult unknown = sim("5:999999");
  ASSERT_EQ(unknown.exit_code, 0) << unknown.out << unknown.err;
  bool counted = false;
  for (int i = 0; i < 100 && !counted; ++i) {
    counted = UnknownEdgeRejects(daemon) == rejects_before + 1;
    if (!counted) std::this_thread::sleep_for(100ms);
  }
  EXPECT_TRUE(counted) << daemon.Log();
  EXPECT_FALSE(Listed(daemon, 999999).has_value());

  const process::RunResult malformed = sim("5");
  EXPECT_EQ(malformed.exit_code, 2);
  EXPECT_NE(malformed.err.find("KEYFRAME:EDGE"), std::string::npos) << malformed.err;

  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
