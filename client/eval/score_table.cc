#include "client/eval/score_table.h"

#include "client/cli/cell_format.h"

namespace placegraph::eval {
namespace {

using Align = cli::TablePrinter::Align;

}  // namespace

ScoreTable::ScoreTable(std::string label_header)
    : table_({{std::move(label_header)},
              {"TP", Align::kRight},
              {"FP", Align::kRight},
              {"FN", Align::kRight},
              {"NTN", Align::kRight},
              {"RTN", Align::kRight},
              {"PRECISION", Align::kRight},
              {"RECALL", Align::kRight},
              {"RR", Align::kRight},
              {"CATEGORY", Align::kRight}}) {}

void ScoreTable::AddRow(const std::string& label, const PlaceScore& s) {
  table_.AddRow({label, std::to_string(s.tp), std::to_string(s.fp), std::to_string(s.fn), std::to_string(s.ntn),
                 std::to_string(s.rtn), cli::FormatFixed(s.precision, 3), cli::FormatFixed(s.recall, 3),
                 cli::FormatFixed(s.rr, 3), s.categories_judged ? cli::FormatFixed(s.category_accuracy, 3) : "-"});
}

void ScoreTable::AddRow(const std::string& label, const ScoreSummary& s) {
  table_.AddRow({label, cli::FormatFixed(s.tp.mean, 1), cli::FormatFixed(s.fp.mean, 1), cli::FormatFixed(s.fn.mean, 1),
                 cli::FormatFixed(s.ntn.mean, 1), cli::FormatFixed(s.rtn.mean, 1), cli::FormatFixed(s.precision.mean, 3),
                 cli::FormatFixed(s.recall.mean, 3), cli::FormatFixed(s.rr.mean, 3),
                 cli::FormatFixed(s.category_accuracy.mean, 3)});
}

}  // namespace placegraph::eval
