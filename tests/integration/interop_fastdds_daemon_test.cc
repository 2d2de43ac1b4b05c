// placegraphd on Fast DDS serving robots on Cyclone DDS, asked by the CLI on Fast DDS; a late
// map-event subscriber on Cyclone. Real daemon and CLI processes, robots as in-process clients.
#include <gtest/gtest.h>

#include "tests/integration/interop_fleet.h"

namespace placegraph::testing {
namespace {

TEST_F(InteropFleet, FastDdsDaemonServesCycloneRobots) {
  StartDaemon(Vendor::kFastDds, Vendor::kFastDds);
  AddRobot(Vendor::kCycloneDds, "cyclone-robot-1");
  AddRobot(Vendor::kCycloneDds, "cyclone-robot-2");
  ExpectEveryKeyframeStoredOnceAndAcknowledged(40);
  ExpectRejectsReach(robots_.front(), 41);
  ExpectQueriesAnswer(robots_.back());
  ExpectLateSubscriberGetsMapEvents(Vendor::kCycloneDds);
  ExpectCleanStop();
}

}  // namespace
}  // namespace placegraph::testing
