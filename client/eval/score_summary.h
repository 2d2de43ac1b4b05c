// Means and standard deviations of place scores over repeated runs (seeds) or over plans, and
// their JSON fields. The places and all commands of placegraph-eval print them.
#ifndef PLACEGRAPH_CLIENT_EVAL_SCORE_SUMMARY_H_
#define PLACEGRAPH_CLIENT_EVAL_SCORE_SUMMARY_H_

#include <vector>

#include "client/cli/json_writer.h"
#include "client/eval/place_scorer.h"

namespace placegraph::eval {

struct MetricSummary {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1); 0 for a single run
};

struct ScoreSummary {
  int runs = 0;
  MetricSummary tp, fp, fn, ntn, rtn, precision, recall, rr, category_accuracy;
};

// Each metric's mean and spread over `scores` (empty: every field 0).
ScoreSummary Summarize(const std::vector<PlaceScore>& scores);
// Each metric's mean and spread over the means of `summaries` (one per plan, say).
ScoreSummary SummarizeMeans(const std::vector<ScoreSummary>& summaries);

// The members "tp", "tp_std", "fp", "fp_std", ... "rr", "rr_std", "category_accuracy", its std.
void WriteSummaryFields(const ScoreSummary& summary, cli::JsonWriter& writer);
// The members "tp" ... "rr", "category_accuracy" of one run into the open object.
void WriteScoreFields(const PlaceScore& score, cli::JsonWriter& writer);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_SCORE_SUMMARY_H_
