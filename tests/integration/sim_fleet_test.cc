// placegraph-sim against a real placegraphd: the demo's path, checked as a user would.
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "client/process/child_process.h"
#include "tests/testing/daemon_process.h"

namespace placegraph::testing {
namespace {

TEST(SimFleet, ThreeSimulatedRobotsHaveEveryKeyframeAcknowledgedAndStored) {
  const std::string dir = process::MakeTempDir("placegraph-sim-fleet");
  DaemonProcess daemon(dir, process::TestDomain());
  ASSERT_TRUE(daemon.Start());
  ASSERT_EQ(daemon.Cli({"map", "create", "sim-floor"}).exit_code, 0);

  process::RunResult sim = placegraph::process::Run(
      {process::BinaryPath("client/sim/placegraph-sim"), "--robots", "3", "--seed", "3", "--map",
       "sim-floor", "--domain", std::to_string(daemon.domain()), "--world-out", dir + "/building",
       "--ack-timeout-s", "60"},
      dir + "/sim", std::chrono::seconds(120));  // the sim gives up first and says on what
  ASSERT_EQ(sim.exit_code, 0) << sim.out << sim.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(sim.out, m, std::regex("3 robots, ([0-9]+) keyframes"))) << sim.out;
  const double published = std::stod(m[1]);
  EXPECT_GT(published, 300);  // a whole building toured, not a few steps

  auto status = daemon.CliJson({"status"});
  ASSERT_TRUE(status);
  double stored = 0;
  ASSERT_EQ((*status)["robots"].size(), 3u);
  for (const JsonValue& r : (*status)["robots"].array()) {
    EXPECT_EQ(r["map_id"].string(), "sim-floor");
    EXPECT_EQ(r["keyframes_stored"].number(), r["last_keyframe_id"].number()) << r["robot_id"].string();
    stored += r["keyframes_stored"].number();
  }
  EXPECT_EQ(stored, published);
  EXPECT_EQ((*status)["rejects_total"].number(), 0);
  EXPECT_EQ(daemon.Stop(), 0) << daemon.Log();
  if (!::testing::Test::HasFailure()) process::RemoveTree(dir);
}

}  // namespace
}  // namespace placegraph::testing
