#include "client/eval/score_summary.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/testing/json_value.h"

namespace placegraph::eval {
namespace {

PlaceScore Score(int64_t tp, int64_t fp, int64_t rtn) {
  PlaceScore s;
  s.tp = tp;
  s.fp = fp;
  s.ntn = tp + fp;
  s.rtn = rtn;
  s.fn = rtn - tp;
  s.precision = static_cast<double>(tp) / static_cast<double>(s.ntn);
  s.recall = static_cast<double>(tp) / static_cast<double>(rtn);
  s.rr = static_cast<double>(s.ntn - rtn) / static_cast<double>(rtn);
  return s;
}

TEST(Summarize, MeanAndSampleStandardDeviationOverRuns) {
  const ScoreSummary s = Summarize({Score(4, 4, 4), Score(4, 0, 4)});  // precision 0.5 and 1.0
  EXPECT_EQ(s.runs, 2);
  EXPECT_DOUBLE_EQ(s.precision.mean, 0.75);
  EXPECT_NEAR(s.precision.std, std::sqrt(2 * 0.25 * 0.25), 1e-12);
  EXPECT_DOUBLE_EQ(s.fp.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.tp.std, 0.0);
  EXPECT_DOUBLE_EQ(s.rr.mean, 0.5);
}

TEST(Summarize, SingleRunHasNoSpread) {
  const ScoreSummary s = Summarize({Score(3, 1, 5)});
  EXPECT_DOUBLE_EQ(s.recall.mean, 0.6);
  EXPECT_DOUBLE_EQ(s.recall.std, 0.0);
}

TEST(SummarizeMeans, AveragesThePlansMeans) {
  const ScoreSummary a = Summarize({Score(4, 4, 4), Score(4, 0, 4)});  // precision mean 0.75
  const ScoreSummary b = Summarize({Score(2, 0, 2)});                  // precision 1.0
  const ScoreSummary both = SummarizeMeans({a, b});
  EXPECT_EQ(both.runs, 2);
  EXPECT_DOUBLE_EQ(both.precision.mean, 0.875);
  EXPECT_DOUBLE_EQ(both.tp.mean, 3.0);
}

TEST(WriteSummaryFields, EveryMetricWithItsSpread) {
  cli::JsonWriter writer;
  writer.BeginObject();
  WriteSummaryFields(Summarize({Score(4, 4, 4), Score(4, 0, 4)}), writer);
  writer.EndObject();
  auto json = testing::JsonValue::Parse(writer.str());
  ASSERT_TRUE(json) << writer.str();
  for (const char* name : {"tp", "fp", "fn", "precision", "recall", "ntn", "rtn", "rr"}) {
    EXPECT_TRUE(json->has(name)) << name;
    EXPECT_TRUE(json->has(std::string(name) + "_std")) << name;
  }
  EXPECT_DOUBLE_EQ((*json)["precision"].number(), 0.75);
}

}  // namespace
}  // namespace placegraph::eval
