// One map fed at once by robots on both vendors: a placegraph-sim process on Cyclone DDS and an
// in-process robot on each vendor, into placegraphd on Fast DDS, asked by the CLI on Cyclone DDS
// (the CLI across vendors); a late map-event subscriber on Cyclone DDS.
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "tests/integration/interop_fleet.h"

namespace placegraph::testing {
namespace {

TEST_F(InteropFleet, RobotsOfBothVendorsShareOneMap) {
  StartDaemon(Vendor::kFastDds, Vendor::kCycloneDds);
  AddRobot(Vendor::kCycloneDds, "cyclone-robot-1");
  AddRobot(Vendor::kFastDds, "fastdds-robot-1");
  // The simulator's robot is robot-1, on Cyclone DDS, in its own process.
  process::ChildProcess sim({process::BinaryPath("client/sim/placegraph-sim"), "--robots", "1", "--seed", "14", "--no-scans",
                    "--map", kMap, "--domain", std::to_string(daemon_->domain()), "--dds",
                    "cyclonedds"},
                   dir_ + "/sim");
  ExpectEveryKeyframeStoredOnceAndAcknowledged(40);
  const std::optional<int> sim_exit = sim.Wait(std::chrono::seconds(60));
  ASSERT_EQ(sim_exit, 0) << sim.Stdout() << sim.Stderr();
  std::smatch published;
  const std::string out = sim.Stdout();
  ASSERT_TRUE(std::regex_search(out, published, std::regex("1 robots[,:] ([0-9]+) keyframes"))) << out;
  auto status = daemon_->CliJson({"status", "--map", kMap});
  ASSERT_TRUE(status);
  double simulated = 0;
  for (const JsonValue& r : (*status)["robots"].array()) {
    const std::string id = r["robot_id"].string();
    if (id != "robot-1") continue;
    EXPECT_EQ(r["keyframes_stored"].number(), r["last_keyframe_id"].number()) << id;
    simulated += r["keyframes_stored"].number();
  }
  EXPECT_EQ(simulated, std::stod(published[1]));
  ExpectRejectsReach(robots_.front(), 41);
  ExpectRejectsReach(robots_.back(), 41);
  ExpectQueriesAnswer(robots_.front());
  ExpectLateSubscriberGetsMapEvents(Vendor::kCycloneDds);
  ExpectCleanStop();
}

}  // namespace
}  // namespace placegraph::testing
