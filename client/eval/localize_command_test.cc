// placegraph-eval localize as a user runs it: flags, exit codes, the JSON line, end to end on a
// small generated building through a real placegraphd (domain 187).
#include <sstream>

#include <gtest/gtest.h>

#include "client/eval/eval_commands.h"
#include "client/eval/eval_test_data.h"

namespace placegraph::eval {
namespace {

struct Output {
  int exit_code = -1;
  std::string out, err;
};

Output RunLocalize(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  Output o;
  o.exit_code = RunLocalizeCommand(args, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

TEST(LocalizeCommand, MissingFloorPlanIsAUsageError) {
  const Output o = RunLocalize({"--sequences", "5"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("--floorplan"), std::string::npos) << o.err;
}

TEST(LocalizeCommand, APlanWithoutCorridorsFails) {
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  const Output o = RunLocalize({"--floorplan", plan.floorplan.string(), "--sequences", "5", "--domain", "187"});
  EXPECT_EQ(o.exit_code, kExitFailed);
  EXPECT_NE(o.err.find("no corridor edge"), std::string::npos) << o.err;
}

TEST(LocalizeCommand, LocalizesSequencesOnAGeneratedBuildingsMap) {
  const Output o = RunLocalize({"--generated", "--seed", "2", "--sequences", "40", "--robots", "2", "--domain", "187", "--json"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  const auto json = testing::LastJsonLine(o.out);
  ASSERT_TRUE(json.has_value()) << o.out;
  EXPECT_EQ((*json)["sequences"].number(), 40);
  const double top1 = (*json)["top1"].number(), top3 = (*json)["top3"].number();
  EXPECT_GE(top3, top1);
  EXPECT_LE(top3, 1.0);
  EXPECT_LE((*json)["unmatched_node"].number() + (*json)["no_map_edge"].number(), 40);
  // A sequence started inside an edge whose one node the classifier missed is refused (no node).
  EXPECT_LE((*json)["errors"].number(), 3);
  EXPECT_GT((*json)["map_built"].number(), 0);
  EXPECT_GT((*json)["graph_edges"].number(), 0);
  // Localized on the building's own graph, far more sequences are found than by chance (about
  // 1 in 30 paths of this length): the harness's truth, the reports and the localizer agree on
  // what a path is. (Measured 0.46 top-1 at seed 2; README of the command gives the limits.)
  EXPECT_GT((*json)["oracle"]["top1"].number(), 0.2) << o.out;
  EXPECT_GE((*json)["oracle"]["top3"].number(), (*json)["oracle"]["top1"].number());
}

}  // namespace
}  // namespace placegraph::eval
