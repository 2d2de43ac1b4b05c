// placegraph-eval junctions and scans as a user runs them: flags, exit codes, the JSON line.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "client/eval/eval_commands.h"
#include "client/eval/eval_test_data.h"
#include "client/eval/plan_split.h"
#include "client/train/junction_training.h"
#include "tests/testing/json_value.h"

namespace placegraph::eval {
namespace {

struct Output {
  int exit_code = -1;
  std::string out;
  std::string err;
  std::optional<placegraph::testing::JsonValue> Json() const { return testing::LastJsonLine(out); }
};

using Command = int (*)(const std::vector<std::string>&, std::ostream&, std::ostream&);

Output RunEval(Command command, const std::vector<std::string>& args) {
  std::ostringstream out, err;
  Output o;
  o.exit_code = command(args, out, err);
  o.out = out.str();
  o.err = err.str();
  return o;
}

TEST(JunctionsCommand, MissingFloorPlanIsAUsageError) {
  const Output o = RunEval(RunJunctionsCommand, {"--seed", "2"});
  EXPECT_EQ(o.exit_code, kExitUsage);
  EXPECT_NE(o.err.find("--floorplan"), std::string::npos) << o.err;
}

TEST(JunctionsCommand, APlanWithoutCorridorsFails) {
  testing::TempDir dir;
  const PlanFiles plan = testing::WriteTwoRoomPlan(dir.path());
  const Output o = RunEval(RunJunctionsCommand, {"--floorplan", plan.floorplan.string(), "--scans", "50"});
  EXPECT_EQ(o.exit_code, kExitFailed);
  EXPECT_NE(o.err.find("corridor"), std::string::npos) << o.err;
}

TEST(JunctionsCommand, ScoresTheShippedModelOnARealPlan) {
  const auto plans = testing::FloorPlanDir();
  if (!plans) GTEST_SKIP() << "../shared/data/floorplans is absent";
  const Output o = RunEval(RunJunctionsCommand,
                       {"--floorplan", (*plans / "office_h.png").string(), "--scans", "300", "--json", "--no-map"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  const auto json = o.Json();
  ASSERT_TRUE(json.has_value()) << o.out;
  EXPECT_EQ((*json)["plan"].string(), "office_h");
  EXPECT_EQ((*json)["scans"].number(), 300);
  // The confusion matrix holds every scan, its diagonal the accuracy.
  double total = 0, right = 0;
  for (const char* t : {"NONE", "END", "T", "L", "CROSS"}) {
    for (const char* p : {"NONE", "END", "T", "L", "CROSS"}) {
      total += (*json)["confusion"][t][p].number();
      right += std::string(t) == p ? (*json)["confusion"][t][p].number() : 0;
    }
  }
  EXPECT_EQ(total + (*json)["skipped"].number(), 300);
  EXPECT_DOUBLE_EQ((*json)["accuracy"].number(), right / total);
  EXPECT_TRUE(json->has("accuracy_without_none"));
  EXPECT_EQ((*json)["by_scanner"].size(), 3u);
  EXPECT_GT((*json)["accuracy"].number(), 0.5);
}

TEST(JunctionsCommand, AllPlansReportsTheTuningAndValidationPlansApart) {
  const auto plans = testing::FloorPlanDir();
  if (!plans) GTEST_SKIP() << "../shared/data/floorplans is absent";
  const Output o = RunEval(RunJunctionsCommand, {"--all-plans", "--floorplans", plans->string(), "--scans", "30",
                                                 "--scanner", "urg-270", "--json", "--no-map"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  const auto json = o.Json();
  ASSERT_TRUE(json.has_value()) << o.out;
  EXPECT_EQ((*json)["plans"].size(), 13u);
  EXPECT_EQ((*json)["tuning"]["plans"].number(), 8);
  EXPECT_EQ((*json)["validation"]["plans"].number(), 5);
  double validation_sum = 0;
  for (const auto& plan : (*json)["plans"].array()) {
    if (plan["set"].string() == "validation") validation_sum += plan["accuracy"].number();
  }
  EXPECT_NEAR((*json)["validation"]["accuracy"].number(), validation_sum / 5, 1e-9) << "the mean over the set's plans";
  EXPECT_NEAR((*json)["validation"]["urg_accuracy"].number(), validation_sum / 5, 1e-9) << "only the URG scanner ran";
}

TEST(JunctionsCommand, TrainingDrawsOnTheTuningPlansOnly) {
  const std::vector<std::string> names = train::TuningPlanNames();
  const std::set<std::string> tuning(names.begin(), names.end());
  EXPECT_EQ(tuning, DefaultPlanSplit().tuning);
}

TEST(JunctionsCommand, FailuresPngDrawsTheMisclassifiedScans) {
  const auto plans = testing::FloorPlanDir();
  if (!plans) GTEST_SKIP() << "../shared/data/floorplans is absent";
  testing::TempDir dir;
  const Output o = RunEval(RunJunctionsCommand, {"--floorplan", (*plans / "lab_b_scan.png").string(), "--scans", "60",
                                                 "--no-map", "--json", "--failures-png", dir.path().string()});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  const auto json = o.Json();
  ASSERT_TRUE(json.has_value()) << o.out;
  const double wrong = 60 - (*json)["skipped"].number() - (*json)["accuracy"].number() *
                                                            (60 - (*json)["skipped"].number());
  size_t pngs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().extension(), ".png");
    EXPECT_NE(entry.path().filename().string().find("_as_"), std::string::npos) << "names truth and prediction";
    ++pngs;
  }
  EXPECT_EQ(static_cast<double>(pngs), std::round(wrong));
}

// One CSV row: a 180°/1° scan of a robot in a 2 m corridor `ahead_m` from a wall across it.
std::string CorridorRow(double ahead_m) {
  std::ostringstream row;
  for (int deg = -90; deg <= 90; ++deg) {
    const double a = deg * std::numbers::pi / 180;
    double r = std::min(12.0, std::abs(std::sin(a)) > 1e-9 ? 1.0 / std::abs(std::sin(a)) : 12.0);
    if (std::cos(a) > 1e-9) r = std::min(r, ahead_m / std::cos(a));
    row << (deg > -90 ? "," : "") << r;
  }
  return row.str();
}

TEST(ScansCommand, ClassifiesEveryRowAndScoresTheLabel) {
  testing::TempDir dir;
  const auto csv = dir.path() / "scans.csv";
  {
    std::ofstream f(csv);
    f << "# a straight corridor, twice, then a dead end\n" << CorridorRow(30) << "\n" << CorridorRow(30) << "\n"
      << CorridorRow(1.5) << "\n";
  }
  const Output o = RunEval(RunScansCommand, {"--csv", csv.string(), "--angle-min-deg", "-90", "--angle-increment-deg", "1",
                                         "--range-max", "12", "--label", "NONE", "--json"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  const auto json = o.Json();
  ASSERT_TRUE(json.has_value()) << o.out;
  ASSERT_EQ((*json)["predictions"].size(), 3u);
  EXPECT_EQ((*json)["predictions"][0].string(), "NONE");
  EXPECT_EQ((*json)["predictions"][2].string(), "END");
  EXPECT_EQ((*json)["counts"]["NONE"].number(), 2);
  EXPECT_NEAR((*json)["accuracy"].number(), 2.0 / 3.0, 1e-9);
}

TEST(ScansCommand, ReadingsBelowTheMinimumRangeAreNoReadings) {
  testing::TempDir dir;
  const auto csv = dir.path() / "blind.csv";
  std::string zeros = "0";
  for (int i = 1; i < 181; ++i) zeros += ",0.05";  // every reading below --range-min 0.1
  std::ofstream(csv) << CorridorRow(30) << "\n" << zeros << "\n";
  const Output o = RunEval(RunScansCommand, {"--csv", csv.string(), "--angle-min-deg", "-90", "--angle-increment-deg", "1",
                                         "--range-max", "12", "--range-min", "0.1", "--json"});
  ASSERT_EQ(o.exit_code, kExitOk) << o.err;
  const auto json = o.Json();
  ASSERT_TRUE(json.has_value());
  EXPECT_EQ((*json)["predictions"][1].string(), "INVALID");
  EXPECT_EQ((*json)["refused"].number(), 1);
}

TEST(ScansCommand, BadFlagsAreUsageErrors) {
  EXPECT_EQ(RunEval(RunScansCommand, {"--angle-min-deg", "-90"}).exit_code, kExitUsage);
  EXPECT_EQ(RunEval(RunScansCommand, {"--csv", "x.csv", "--angle-min-deg", "-90", "--angle-increment-deg", "0",
                                  "--range-max", "12"}).exit_code,
            kExitUsage);
  const Output label = RunEval(RunScansCommand, {"--csv", "x.csv", "--angle-min-deg", "-90", "--angle-increment-deg", "1",
                                             "--range-max", "12", "--label", "Y"});
  EXPECT_EQ(label.exit_code, kExitUsage);
  EXPECT_NE(label.err.find("--label"), std::string::npos) << label.err;
}

TEST(ScansCommand, AMissingFileFails) {
  const Output o = RunEval(RunScansCommand, {"--csv", "/nonexistent/scans.csv", "--angle-min-deg", "-90",
                                         "--angle-increment-deg", "1", "--range-max", "12"});
  EXPECT_EQ(o.exit_code, kExitFailed);
}

}  // namespace
}  // namespace placegraph::eval
