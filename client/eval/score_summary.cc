#include "client/eval/score_summary.h"

#include <array>
#include <cmath>
#include <string>

namespace placegraph::eval {
namespace {

// The metrics in the order they are printed, with their JSON names.
constexpr std::array<std::pair<const char*, MetricSummary ScoreSummary::*>, 9> kMetrics = {{
    {"tp", &ScoreSummary::tp},
    {"fp", &ScoreSummary::fp},
    {"fn", &ScoreSummary::fn},
    {"precision", &ScoreSummary::precision},
    {"recall", &ScoreSummary::recall},
    {"ntn", &ScoreSummary::ntn},
    {"rtn", &ScoreSummary::rtn},
    {"rr", &ScoreSummary::rr},
    {"category_accuracy", &ScoreSummary::category_accuracy},
}};
using MetricRow = std::array<double, kMetrics.size()>;  // one value per metric, kMetrics order

MetricRow RowOf(const PlaceScore& s) {
  return {static_cast<double>(s.tp),  static_cast<double>(s.fp),  static_cast<double>(s.fn), s.precision, s.recall,
          static_cast<double>(s.ntn), static_cast<double>(s.rtn), s.rr, s.category_accuracy};
}

MetricRow MeansOf(const ScoreSummary& s) {
  MetricRow row{};
  for (size_t m = 0; m < kMetrics.size(); ++m) row[m] = (s.*kMetrics[m].second).mean;
  return row;
}

ScoreSummary SummarizeRows(const std::vector<MetricRow>& rows) {
  ScoreSummary summary;
  summary.runs = static_cast<int>(rows.size());
  if (rows.empty()) return summary;
  const double n = static_cast<double>(rows.size());
  for (size_t m = 0; m < kMetrics.size(); ++m) {
    MetricSummary& metric = summary.*kMetrics[m].second;
    for (const MetricRow& row : rows) metric.mean += row[m] / n;
    if (rows.size() < 2) continue;
    double squares = 0.0;
    for (const MetricRow& row : rows) squares += (row[m] - metric.mean) * (row[m] - metric.mean);
    metric.std = std::sqrt(squares / (n - 1.0));
  }
  return summary;
}

}  // namespace

ScoreSummary Summarize(const std::vector<PlaceScore>& scores) {
  std::vector<MetricRow> rows;
  for (const PlaceScore& s : scores) rows.push_back(RowOf(s));
  return SummarizeRows(rows);
}

ScoreSummary SummarizeMeans(const std::vector<ScoreSummary>& summaries) {
  std::vector<MetricRow> rows;
  for (const ScoreSummary& s : summaries) rows.push_back(MeansOf(s));
  return SummarizeRows(rows);
}

void WriteSummaryFields(const ScoreSummary& summary, cli::JsonWriter& writer) {
  for (const auto& [name, member] : kMetrics) {
    writer.Field(name, (summary.*member).mean).Field(std::string(name) + "_std", (summary.*member).std);
  }
}

void WriteScoreFields(const PlaceScore& score, cli::JsonWriter& writer) {
  writer.Field("tp", score.tp)
      .Field("fp", score.fp)
      .Field("fn", score.fn)
      .Field("precision", score.precision)
      .Field("recall", score.recall)
      .Field("ntn", score.ntn)
      .Field("rtn", score.rtn)
      .Field("rr", score.rr)
      .Field("category_accuracy", score.category_accuracy);
}

}  // namespace placegraph::eval
