#include <gtest/gtest.h>

#include "client/cli/printed_reply.h"

namespace placegraph::cli {
namespace {

const CommandInterface& Verb(const std::string& word) {
  static const auto commands = CreateEdgeCommands();
  for (const auto& c : commands) {
    if (c->name() == "edge " + word) return *c;
  }
  assert(false && "no such edge command");
  return *commands[0];
}

core::EdgeReply OneBlocked() {
  core::EdgeReply reply;
  core::EdgeListing e;
  e.edge_id = 3;
  e.from_id = 1;
  e.to_kind = core::NodeKind::kJunction;
  e.to_id = 5;
  e.length_m = 9.5;
  e.traversals = 4;
  e.blocked = true;
  e.reason = "pallet";
  e.changed_by = "cli";
  reply.edges.push_back(e);
  reply.restrictions.push_back({3, "tall-bot", "low door"});
  return reply;
}

TEST(EdgeCommands, ListPrintsEdgesAndRestrictions) {
  const std::string text = PrintedReply(Verb("list"), OneBlocked(), {"--map", "lab"});
  EXPECT_NE(text.find("map lab: 1 edges"), std::string::npos) << text;
  EXPECT_NE(text.find("place:1"), std::string::npos) << text;
  EXPECT_NE(text.find("junction:5"), std::string::npos) << text;
  EXPECT_NE(text.find("blocked  pallet"), std::string::npos) << text;
  EXPECT_NE(text.find("tall-bot  low door"), std::string::npos) << text;
}

TEST(EdgeCommands, ListJsonHasEveryField) {
  const std::string json = PrintedReply(Verb("list"), OneBlocked(), {"--map", "lab", "--json"});
  EXPECT_EQ(json.substr(0, 54), "{\"map_id\":\"lab\",\"edges\":[{\"edge_id\":3,\"from\":\"place:1\"");
  EXPECT_NE(json.find("\"blocked\":true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"restrictions\":[{\"edge_id\":3,\"robot_id\":\"tall-bot\",\"reason\":\"low door\"}]"),
            std::string::npos)
      << json;
}

TEST(EdgeCommands, BlockNeedsANumericIdAndRestrictARobot) {
  EXPECT_FALSE(Verb("block").CheckArguments(ParsedFlags(Verb("block"), {"x7", "--map", "lab"})).ok());
  EXPECT_TRUE(Verb("block").CheckArguments(ParsedFlags(Verb("block"), {"7", "--map", "lab"})).ok());
  EXPECT_FALSE(Verb("block").CheckArguments(ParsedFlags(Verb("block"), {"7"})).ok());
  EXPECT_EQ(Verb("restrict").CheckArguments(ParsedFlags(Verb("restrict"), {"7", "--map", "lab"})).message(),
            "edge restrict needs --robot");
}

TEST(EdgeCommands, BlockSaysWhatItDid) {
  EXPECT_EQ(PrintedReply(Verb("block"), OneBlocked(), {"3", "--map", "lab", "--reason", "pallet"}),
            "map lab: edge 3 blocked\n");
  EXPECT_EQ(PrintedReply(Verb("restrict"), OneBlocked(), {"3", "--map", "lab", "--robot", "tall-bot"}),
            "map lab: edge 3 restricted for tall-bot\n");
}

}  // namespace
}  // namespace placegraph::cli
