// placegraph-eval's commands as a user runs them: flags, exit codes, the closing JSON line.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "client/eval/default_segmenter.h"
#include "client/eval/eval_commands.h"
#include "client/eval/eval_test_data.h"
#include "tests/testing/json_value.h"

namespace placegraph::eval {
namespace {

using placegraph::testing::JsonValue;

struct Output {
  int exit_code = -1;
  std::string out;
  std::string err;
  std::optional<JsonValue> Json() const { return testing::LastJsonLine(out); }
};

using Command = int (*)(const std::vector<std::string>&, const SegmenterFactory&, std::ostream&, std::ostream&);

Output RunCommand(Command command, const std::vector<std::string>& args) {
  std::ostringstream out, err;
  Output o;
  o.exit_code = command(args, CreateDefaultSegmenter, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

Output Places(const std::vector<std::string>& args) { return RunCommand(RunPlacesCommand, args); }
Output All(const std::vector<std::string>& args) { return RunCommand(RunAllCommand, args); }
Output Fleet(const std::vector<std::string>& args) { return RunCommand(RunFleetCommand, args); }

// Fails the calling test when this build cannot make the default segmenter: every command below
// needs it, and a build without it is broken, not incomplete.
#define REQUIRE_SEGMENTER()                                                                   \
  do {                                                                                              \
    auto probe = CreateDefaultSegmenter(mapping::st360::Ablation::kNone);                           \
    ASSERT_TRUE(probe.ok()) << "no place segmenter: " << probe.status().message();                  \
  } while (false)

TEST(PlacesCommand, MissingFloorPlanIsAUsageError) {
  const Output o = Places({"--robots", "2"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("--floorplan"), std::string::npos) << o.err;
}

TEST(PlacesCommand, UnreadableFloorPlanFails) {
  const Output o = Places({"--floorplan", "/nonexistent/plan.png"});
  EXPECT_EQ(o.exit_code, kExitFailed);
  EXPECT_NE(o.err.find("/nonexistent/plan"), std::string::npos) << o.err;
}

TEST(PlacesCommand, MissingDaemonBinaryIsAUsageError) {
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  const Output o = Places({"--floorplan", plan.floorplan.string(), "--via-daemon", "--placegraphd", "/nonexistent/pgd"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("/nonexistent/pgd"), std::string::npos) << o.err;
}

TEST(PlacesCommand, BadResolutionIsAUsageError) {
  const Output o = Places({"--floorplan", "x.png", "--resolution", "fine"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("--resolution"), std::string::npos) << o.err;
}

TEST(PlacesCommand, TwoRoomPlanPrintsTheScoresAsTheLastLineAndDraws) {
  REQUIRE_SEGMENTER();
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  const auto png = dir.path() / "two_rooms_places.png";
  const Output o = Places({"--floorplan", plan.floorplan.string(), "--robots", "2", "--repeat", "2", "--png",
                           png.string()});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  auto json = o.Json();
  ASSERT_TRUE(json) << o.out;
  for (const char* name : {"tp", "fp", "fn", "precision", "recall", "ntn", "rtn", "rr"}) {
    EXPECT_TRUE(json->has(name)) << name;
    EXPECT_TRUE(json->has(std::string(name) + "_std")) << name;
  }
  EXPECT_EQ((*json)["rtn"].number(), 2);  // both rooms visited
  EXPECT_EQ((*json)["runs"].size(), 2u);
  EXPECT_EQ((*json)["tp"].number() + (*json)["fn"].number(), 2);
  EXPECT_TRUE(std::filesystem::exists(png));
}

TEST(PlacesCommand, JsonFlagPrintsOnlyTheObject) {
  REQUIRE_SEGMENTER();
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  const Output o = Places({"--floorplan", plan.floorplan.string(), "--robots", "1", "--json"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  EXPECT_TRUE(JsonValue::Parse(o.out)) << o.out;
}

TEST(PlacesCommand, AProfileChangesWhatTheRobotsSendAndIsNamedInTheJson) {
  REQUIRE_SEGMENTER();
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  const std::vector<std::string> args = {"--floorplan", plan.floorplan.string(), "--robots", "2", "--json"};
  const Output ideal = Places(args);
  std::vector<std::string> harsh_args = args;
  harsh_args.insert(harsh_args.end(), {"--profile", "harsh"});
  const Output harsh = Places(harsh_args);
  ASSERT_EQ(ideal.exit_code, kExitOk) << ideal.err;
  ASSERT_EQ(harsh.exit_code, kExitOk) << harsh.err;
  auto ideal_json = ideal.Json(), harsh_json = harsh.Json();
  ASSERT_TRUE(ideal_json && harsh_json);
  EXPECT_EQ((*ideal_json)["profile"].string(), "ideal");
  EXPECT_EQ((*harsh_json)["profile"].string(), "harsh");
  // Tracking losses drop keyframes: the same seed sends a different run.
  EXPECT_NE((*ideal_json)["keyframes"].number(), (*harsh_json)["keyframes"].number());
  EXPECT_EQ(Places({"--floorplan", plan.floorplan.string(), "--profile", "perfect"}).exit_code, kExitUsage);
}

TEST(PlacesCommand, RealPlanEndToEnd) {
  REQUIRE_SEGMENTER();
  auto plans = testing::FloorPlanDir();
  if (!plans) GTEST_SKIP() << "../shared/data/floorplans not found (set PLACEGRAPH_SHARED_DIR)";
  const Output o = Places({"--floorplan", (*plans / "Freiburg52_scan.png").string(), "--robots", "3", "--seed", "1"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  auto json = o.Json();
  ASSERT_TRUE(json) << o.out;
  EXPECT_EQ((*json)["plan"].string(), "Freiburg52_scan");
  EXPECT_EQ((*json)["rtn"].number(), 10);  // every room of ../shared/data/README.md's table visited
  EXPECT_EQ((*json)["tp"].number() + (*json)["fp"].number(), (*json)["ntn"].number());
  EXPECT_GE((*json)["tp"].number(), 1);  // quality floors are the segmenter's tests, not these
}

TEST(AllCommand, MissingGivenFolderFails) {
  const Output o = All({"--floorplans", "/nonexistent/floorplans"});
  EXPECT_EQ(o.exit_code, kExitFailed);
  EXPECT_NE(o.err.find("/nonexistent/floorplans"), std::string::npos) << o.err;
}

TEST(AllCommand, AbsentDefaultFolderIsSkippedWithAReason) {
  testing::TempDir dir;
  const char* old = std::getenv("PLACEGRAPH_SHARED_DIR");
  const std::string saved = old ? old : "";
  setenv("PLACEGRAPH_SHARED_DIR", (dir.path() / "no-shared").c_str(), 1);
  const Output o = All({});
  old ? setenv("PLACEGRAPH_SHARED_DIR", saved.c_str(), 1) : unsetenv("PLACEGRAPH_SHARED_DIR");
  EXPECT_EQ(o.exit_code, kExitOk) << o.err;
  auto json = o.Json();
  ASSERT_TRUE(json) << o.out;
  EXPECT_NE((*json)["skipped"].string().find("no-shared"), std::string::npos) << o.out;
}

TEST(AllCommand, EveryPlanOfAFolderHasARowAndTheMeanCloses) {
  REQUIRE_SEGMENTER();
  testing::TempDir dir;
  testing::WriteTwoRoomPlan(dir.path());
  const Output o = All({"--floorplans", dir.path().string(), "--robots", "2"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  EXPECT_NE(o.out.find("two_rooms"), std::string::npos);
  EXPECT_NE(o.out.find("mean"), std::string::npos);
  auto json = o.Json();
  ASSERT_TRUE(json) << o.out;
  ASSERT_EQ((*json)["plans"].size(), 1u);
  EXPECT_EQ((*json)["plans"][0]["plan"].string(), "two_rooms");
  EXPECT_EQ((*json)["mean"]["rtn"].number(), 2);
  EXPECT_EQ((*json)["mean"]["min_precision_plan"].string(), "two_rooms");
}

TEST(AllCommand, TuningAndValidationPlansAreReportedApart) {
  REQUIRE_SEGMENTER();
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  std::filesystem::copy_file(plan.floorplan, dir.path() / "twin.png");
  std::filesystem::copy_file(plan.ground_truth, dir.path() / "twin_gt_segmentation.png");
  const auto split = dir.path() / "split.txt";
  std::ofstream(split) << "tuning twin\n";
  const Output o = All({"--floorplans", dir.path().string(), "--robots", "1", "--split", split.string()});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  EXPECT_NE(o.out.find("mean tuning (1)"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("mean validation (1)"), std::string::npos) << o.out;
  auto json = o.Json();
  ASSERT_TRUE(json) << o.out;
  ASSERT_EQ((*json)["tuning"]["plans"].size(), 1u);
  EXPECT_EQ((*json)["tuning"]["plans"][0].string(), "twin");
  ASSERT_EQ((*json)["validation"]["plans"].size(), 1u);  // a plan the split does not name is validation
  EXPECT_EQ((*json)["validation"]["plans"][0].string(), "two_rooms");
  EXPECT_EQ((*json)["mean"]["plans"].size(), 2u);

  std::ofstream(split) << "tuning twin\nvalidation twin\n";  // a plan cannot be in both
  const Output both = All({"--floorplans", dir.path().string(), "--split", split.string()});
  EXPECT_EQ(both.exit_code, kExitUsage);
  EXPECT_NE(both.err.find("both"), std::string::npos) << both.err;
}

TEST(FleetCommand, TheSameFleetSizeOnBothSidesIsAUsageError) {
  const Output o = Fleet({"--robots", "2", "--against", "2"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("--against must differ from --robots"), std::string::npos) << o.err;
}

TEST(FleetCommand, ComparesWhatAllGivesForEachFleetOnTheSameSeeds) {
  REQUIRE_SEGMENTER();
  testing::TempDir dir;
  testing::WriteTwoRoomPlan(dir.path());
  const std::vector<std::string> common = {"--floorplans", dir.path().string(), "--repeat", "2", "--seed", "3"};
  const auto with = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), common.begin(), common.end());
    return extra;
  };
  const Output fleet = Fleet(with({"--robots", "2", "--against", "1"}));
  ASSERT_EQ(fleet.exit_code, kExitOk) << fleet.err;
  EXPECT_NE(fleet.out.find("2 robots against 1"), std::string::npos) << fleet.out;
  const Output two = All(with({"--robots", "2"}));
  const Output one = All(with({"--robots", "1"}));
  ASSERT_EQ(two.exit_code, kExitOk) << two.err;
  ASSERT_EQ(one.exit_code, kExitOk) << one.err;
  auto f = fleet.Json(), t = two.Json(), s = one.Json();
  ASSERT_TRUE(f && t && s);
  ASSERT_EQ((*f)["plans"].size(), 1u);
  const JsonValue& plan = (*f)["plans"][0];
  EXPECT_EQ(plan["plan"].string(), "two_rooms");
  EXPECT_DOUBLE_EQ(plan["rr"].number(), (*t)["plans"][0]["rr"].number());
  EXPECT_DOUBLE_EQ(plan["rr_against"].number(), (*s)["plans"][0]["rr"].number());
  EXPECT_DOUBLE_EQ(plan["recall_against"].number(), (*s)["plans"][0]["recall"].number());
  EXPECT_NEAR(plan["rr_diff"].number(), plan["rr"].number() - plan["rr_against"].number(), 1e-12);
  // The one plan is named by no split: it is a validation plan, and the validation means are its figures.
  EXPECT_EQ((*f)["tuning"]["plans"].size(), 0u);
  ASSERT_EQ((*f)["validation"]["plans"].size(), 1u);
  EXPECT_DOUBLE_EQ((*f)["validation"]["rr"].number(), plan["rr"].number());
  EXPECT_DOUBLE_EQ((*f)["validation"]["recall_against"].number(), plan["recall_against"].number());
  // Redundant nodes per room, seed by seed: FP / RTN of each run of the 2-robot fleet.
  double fp_per_room = 0.0;
  for (size_t i = 0; i < (*t)["plans"][0]["runs"].size(); ++i) {
    const JsonValue& run = (*t)["plans"][0]["runs"][i];
    fp_per_room += run["fp"].number() / run["rtn"].number() / 2.0;
  }
  EXPECT_NEAR(plan["fp_per_room"].number(), fp_per_room, 1e-12);
  const bool higher = plan["rr_diff"].number() > 0.0;
  EXPECT_EQ((*f)["rr_higher"].size(), higher ? 1u : 0u);
}

}  // namespace
}  // namespace placegraph::eval
