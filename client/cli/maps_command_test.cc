#include <gtest/gtest.h>

#include "client/cli/command_interface.h"
#include "client/cli/printed_reply.h"

namespace placegraph::cli {
namespace {

core::MapQueryReply TwoMaps() {
  core::MapQueryReply reply;
  reply.maps.push_back({.map_id = "lab",
                        .created_ns = 1'714'564'800'000'000'000,
                        .keyframes = 1200,
                        .robots = 2,
                        .places = 14,
                        .junctions = 6,
                        .edges = 21});
  reply.maps.push_back({.map_id = "floor-2", .created_ns = 1'714'568'400'000'000'000});
  return reply;
}

TEST(MapsCommand, TableListsEveryMapWithItsCounts) {
  EXPECT_EQ(PrintedReply(*CreateMapsCommand(), TwoMaps(), {}),
            "MAP      CREATED (UTC)        KEYFRAMES  ROBOTS  PLACES  JUNCTIONS  EDGES\n"
            "-------  -------------------  ---------  ------  ------  ---------  -----\n"
            "lab      2024-05-01 12:00:00       1200       2      14          6     21\n"
            "floor-2  2024-05-01 13:00:00          0       0       0          0      0\n");
}

TEST(MapsCommand, JsonListsEveryMap) {
  EXPECT_EQ(PrintedReply(*CreateMapsCommand(), TwoMaps(), {"--json"}),
            R"({"maps":[{"map_id":"lab","created_ns":1714564800000000000,"keyframes":1200,)"
            R"("robots":2,"places":14,"junctions":6,"edges":21},)"
            R"({"map_id":"floor-2","created_ns":1714568400000000000,"keyframes":0,"robots":0,)"
            R"("places":0,"junctions":0,"edges":0}]})"
            "\n");
}

TEST(MapsCommand, NoMapsTellsHowToCreateOne) {
  const core::MapQueryReply none;
  EXPECT_NE(PrintedReply(*CreateMapsCommand(), none, {}).find("placegraph map create NAME"),
            std::string::npos);
  EXPECT_EQ(PrintedReply(*CreateMapsCommand(), none, {"--json"}), "{\"maps\":[]}\n");
}

}  // namespace
}  // namespace placegraph::cli
