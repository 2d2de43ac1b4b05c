#include <gtest/gtest.h>

#include "client/cli/command_interface.h"
#include "client/cli/printed_reply.h"

namespace placegraph::cli {
namespace {

core::LocalizeReply TwoPaths() {
  core::LocalizeReply reply;
  reply.hypotheses = {{{4, 5}, 0.72, 9, 12.4, 3.5, -2},
                      {{2, 3}, 0.531, 7, 11.0, -8.25, 1}};
  return reply;
}

TEST(LocalizeCommand, PrintsTheRankedPaths) {
  EXPECT_EQ(PrintedReply(*CreateLocalizeCommand(), TwoPaths(), {"--map", "lab", "--observation", "obs.json"}),
            "RANK      W  JUNCTIONS  EDGE  ALONG (m)  POSITION\n"
            "----  -----  ---------  ----  ---------  -----------\n"
            "   1  0.720  4 > 5         9       12.4  (3.5, -2.0)\n"
            "   2  0.531  2 > 3         7       11.0  (-8.2, 1.0)\n");
}

TEST(LocalizeCommand, JsonHoldsEveryField) {
  EXPECT_EQ(PrintedReply(*CreateLocalizeCommand(), TwoPaths(), {"--map", "lab", "--observation", "obs.json", "--json"}),
            R"({"map_id":"lab","hypotheses":[{"rank":1,"weight":0.72,"junctions":[4,5],"edge_id":9,"along_m":12.4,)"
            R"("x":3.5,"y":-2},{"rank":2,"weight":0.531,"junctions":[2,3],"edge_id":7,"along_m":11,"x":-8.25,"y":1}]})"
            "\n");
}

TEST(LocalizeCommand, NoFittingPathIsSaid) {
  EXPECT_EQ(PrintedReply(*CreateLocalizeCommand(), core::LocalizeReply{}, {"--map", "lab", "--observation", "o.json"}),
            "no path of map lab fits the observation\n");
}

TEST(LocalizeCommand, NeedsAMapAndAnObservation) {
  auto command = CreateLocalizeCommand();
  EXPECT_EQ(command->CheckArguments(ParsedFlags(*command, {"--observation", "o.json"})).message(),
            "localize needs --map");
  EXPECT_EQ(command->CheckArguments(ParsedFlags(*command, {"--map", "lab"})).message(),
            "localize needs --observation FILE.json");
  EXPECT_EQ(command->CheckArguments(ParsedFlags(*command, {"--map", "lab", "--observation", "/nonexistent.json"}))
                .message(),
            "--observation '/nonexistent.json': cannot be read");
}

}  // namespace
}  // namespace placegraph::cli
