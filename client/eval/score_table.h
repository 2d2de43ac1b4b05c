// A person's view of place scores: one row per run or per plan, then the mean. The places and
// all commands print it above their closing JSON line.
#ifndef PLACEGRAPH_CLIENT_EVAL_SCORE_TABLE_H_
#define PLACEGRAPH_CLIENT_EVAL_SCORE_TABLE_H_

#include <ostream>
#include <string>

#include "client/cli/table_printer.h"
#include "client/eval/place_scorer.h"
#include "client/eval/score_summary.h"

namespace placegraph::eval {

class ScoreTable {
 public:
  // `label_header` names the first column ("SEED", "PLAN").
  explicit ScoreTable(std::string label_header);

  // Counts as integers, ratios with three decimals.
  void AddRow(const std::string& label, const PlaceScore& score);
  // Means; counts with one decimal.
  void AddRow(const std::string& label, const ScoreSummary& summary);
  void Print(std::ostream& out) const { table_.Print(out); }

 private:
  cli::TablePrinter table_;
};

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_SCORE_TABLE_H_
