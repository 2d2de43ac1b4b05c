#include <gtest/gtest.h>

#include "client/cli/junction_layer_listing.h"
#include "client/cli/printed_reply.h"
#include "service/core/junction_graph.h"

namespace placegraph::cli {
namespace {

JunctionLayerListing Listed(core::JunctionsReply reply) {
  JunctionLayerListing listing;
  listing.layer = std::move(reply);
  return listing;
}

core::JunctionsReply TwoJunctions() {
  core::JunctionsReply reply;
  reply.junctions = {{1, core::JunctionType::kT, 2.0, 3.5, 9, 4}, {2, core::JunctionType::kEnd, 12.25, 3.5, 2, 0}};
  reply.edges = {{core::kCorridorEdgeIdBase + 1, 1, 2, 10.4, -1.5707963267948966, 3}};
  reply.junction_count = 2;
  reply.edge_count = 1;
  return reply;
}

TEST(JunctionsCommand, PrintsJunctionsThenCorridorEdges) {
  EXPECT_EQ(PrintedReply(*CreateJunctionsCommand(), Listed(TwoJunctions()), {"--map", "lab"}),
            "JUNCTION  TYPE  POSITION     OBSERVATIONS  PLACE  ORIGIN\n"
            "--------  ----  -----------  ------------  -----  --------\n"
            "       1  T     (2.0, 3.5)              9      4  observed\n"
            "       2  END   (12.2, 3.5)             2      -  observed\n"
            "\n"
            "EDGE  FROM  TO  LENGTH (m)  TURN (deg)  TRAVERSALS  WIDTH (m)\n"
            "----  ----  --  ----------  ----------  ----------  ---------\n"
            "   1     1   2        10.4         -90           3          -\n");
}

// A prior junction confirmed by junction 1, one still prior, and the prior corridor between them.
TEST(JunctionsCommand, PriorJunctionsShowTheirOriginAndCorridorWidth) {
  core::JunctionsReply reply = TwoJunctions();
  reply.junctions[0].origin = core::JunctionOrigin::kConfirmed;
  reply.junctions[0].matched_id = core::kPriorIdBase + 1;
  core::JunctionInfo prior;
  prior.junction_id = core::kPriorIdBase + 2;
  prior.type = core::JunctionType::kL;
  prior.x = 20.0;
  prior.y = 3.5;
  prior.origin = core::JunctionOrigin::kPrior;
  reply.junctions.push_back(prior);
  core::CorridorEdgeInfo corridor;
  corridor.edge_id = core::kPriorIdBase + 1;
  corridor.from_id = 1;
  corridor.to_id = core::kPriorIdBase + 2;
  corridor.length_m = 18.0;
  corridor.width_m = 1.8;
  reply.edges.push_back(corridor);
  const std::string printed = PrintedReply(*CreateJunctionsCommand(), Listed(reply), {"--map", "lab"});
  EXPECT_NE(printed.find("confirmed (P1)"), std::string::npos) << printed;
  EXPECT_NE(printed.find("P2  L     (20.0, 3.5)             0      -  prior"), std::string::npos) << printed;
  EXPECT_NE(printed.find("P1     1  P2        18.0           0           0        1.8"), std::string::npos) << printed;
}

TEST(JunctionsCommand, JsonHoldsEveryField) {
  EXPECT_EQ(PrintedReply(*CreateJunctionsCommand(), Listed(TwoJunctions()), {"--map", "lab", "--json"}),
            "{\"map_id\":\"lab\",\"junctions\":[{\"id\":1,\"type\":\"T\",\"x\":2,\"y\":3.5,\"observations\":9,"
            "\"place_id\":4,\"origin\":\"observed\",\"matched_id\":0},{\"id\":2,\"type\":\"END\",\"x\":12.25,\"y\":3.5,"
            "\"observations\":2,\"place_id\":0,\"origin\":\"observed\",\"matched_id\":0}],"
            "\"edges\":[{\"id\":281474976710657,\"from\":1,\"to\":2,\"length_m\":10.4,\"heading_change_deg\":-90,"
            "\"traversals\":3,\"width_m\":0}],\"junction_count\":2,\"edge_count\":1}\n");
}

TEST(JunctionsCommand, AnEmptyLayerSaysSo) {
  EXPECT_EQ(PrintedReply(*CreateJunctionsCommand(), Listed(core::JunctionsReply{}), {"--map", "lab"}),
            "no junctions in map lab yet\n");
}

TEST(JunctionsCommand, MoreThanTheReplyListsIsCounted) {
  core::JunctionsReply reply = TwoJunctions();
  reply.junction_count = 4100;
  reply.edges.clear();
  const std::string printed = PrintedReply(*CreateJunctionsCommand(), Listed(reply), {"--map", "lab"});
  EXPECT_NE(printed.find("and 4098 more junctions\n"), std::string::npos) << printed;
}

TEST(JunctionsCommand, WithObjectsListsEachEdgesObjectsByClassName) {
  JunctionLayerListing listing = Listed(TwoJunctions());
  listing.with_objects = true;
  listing.objects = {{core::kCorridorEdgeIdBase + 1, 3, 58, 1, 4.125, -1.25, 1, 2, 0}};
  const std::string printed = PrintedReply(*CreateJunctionsCommand(), listing, {"--map", "lab", "--objects"});
  EXPECT_NE(printed.find("EDGE  OBJECT  CLASS"), std::string::npos) << printed;
  EXPECT_NE(printed.find("   1       3  potted plant"), std::string::npos) << printed;
  EXPECT_NE(printed.find("-1.25"), std::string::npos) << printed;
  const std::string json = PrintedReply(*CreateJunctionsCommand(), listing, {"--map", "lab", "--objects", "--json"});
  EXPECT_NE(json.find(R"("edge_objects":[{"id":3,"edge":281474976710657,"class_id":58,"class":"potted plant","reference":1,)"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("visibility":1,"observations":2,"missed_passes":0})"), std::string::npos) << json;
}

TEST(JunctionsCommand, WithObjectsOnAMapWithoutAnySaysSo) {
  JunctionLayerListing listing = Listed(TwoJunctions());
  listing.with_objects = true;
  EXPECT_NE(PrintedReply(*CreateJunctionsCommand(), listing, {"--map", "lab", "--objects"}).find("no edge objects yet"),
            std::string::npos);
}

}  // namespace
}  // namespace placegraph::cli
