#include "client/eval/plan_split.h"

#include <fstream>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::eval {
namespace {

TEST(PlanSplit, TheDefaultSplitIsValidAndHoldsThe13SharedPlans) {
  const PlanSplit split = DefaultPlanSplit();
  EXPECT_TRUE(split.Validate().ok()) << split.Validate().ToString();
  EXPECT_EQ(split.tuning.size(), 8u);
  EXPECT_EQ(split.validation.size(), 5u);
  EXPECT_EQ(split.SetOf("office_a"), PlanSet::kTuning);
  EXPECT_EQ(split.SetOf("office_c"), PlanSet::kValidation);
}

TEST(PlanSplit, APlanNamedInNeitherSetIsValidation) {
  EXPECT_EQ(DefaultPlanSplit().SetOf("office_b"), PlanSet::kValidation);
}

TEST(PlanSplit, APlanInBothSetsIsRefused) {
  PlanSplit split{.tuning = {"a", "b"}, .validation = {"b"}};
  const Status s = split.Validate();
  EXPECT_EQ(s.code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(s.message().find("'b'"), std::string::npos) << s.message();
}

TEST(ReadPlanSplit, ReadsBothSetsAndNamesTheLineOfAPlanInBoth) {
  sim::testing::TempDir dir;
  const auto file = dir.path() / "split.txt";
  std::ofstream(file) << "# tuning first\ntuning lab_ipa\n\nvalidation office_c  # reported only\n";
  auto split = ReadPlanSplit(file);
  ASSERT_TRUE(split.ok()) << split.status().ToString();
  EXPECT_EQ(split->tuning, std::set<std::string>{"lab_ipa"});
  EXPECT_EQ(split->validation, std::set<std::string>{"office_c"});

  std::ofstream(file) << "tuning lab_ipa\nvalidation lab_ipa\n";
  split = ReadPlanSplit(file);
  EXPECT_EQ(split.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(split.status().message().find("split.txt:2"), std::string::npos) << split.status().message();
}

TEST(ReadPlanSplit, AnUnknownWordOrAMissingFileIsAnError) {
  sim::testing::TempDir dir;
  const auto file = dir.path() / "split.txt";
  std::ofstream(file) << "train lab_ipa\n";
  EXPECT_EQ(ReadPlanSplit(file).status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(ReadPlanSplit(dir.path() / "none.txt").status().code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace placegraph::eval
