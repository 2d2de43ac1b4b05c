// placegraphd on Cyclone DDS serving robots on Fast DDS, asked by the CLI on Cyclone DDS; a late
// map-event subscriber on Fast DDS. Real daemon and CLI processes, robots as in-process clients.
#include <gtest/gtest.h>

#include "tests/integration/interop_fleet.h"

namespace placegraph::testing {
namespace {

TEST_F(InteropFleet, CycloneDaemonServesFastDdsRobots) {
  StartDaemon(Vendor::kCycloneDds, Vendor::kCycloneDds);
  AddRobot(Vendor::kFastDds, "fastdds-robot-1");
  AddRobot(Vendor::kFastDds, "fastdds-robot-2");
  ExpectEveryKeyframeStoredOnceAndAcknowledged(40);
  ExpectRejectsReach(robots_.front(), 41);
  ExpectQueriesAnswer(robots_.back());
  ExpectLateSubscriberGetsMapEvents(Vendor::kFastDds);
  ExpectCleanStop();
}

}  // namespace
}  // namespace placegraph::testing
