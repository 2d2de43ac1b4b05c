#include "client/eval/junction_map_scorer.h"

#include <algorithm>
#include <tuple>

namespace placegraph::eval {
namespace {

double Ratio(size_t a, size_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }

}  // namespace

Status JunctionMapScorerOptions::Validate() const {
  if (!(match_radius_m > 0.0)) return InvalidArgument("match_radius_m must be > 0");
  return Status::Ok();
}

Result<JunctionMapScore> ScoreJunctionMap(const std::vector<JunctionPoint>& built,
                                          const std::vector<JunctionPoint>& truth,
                                          const JunctionMapScorerOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  const double radius2 = options.match_radius_m * options.match_radius_m;
  for (size_t b = 0; b < built.size(); ++b) {
    for (size_t t = 0; t < truth.size(); ++t) {
      const double d2 = (built[b].position - truth[t].position).squaredNorm();
      if (d2 <= radius2) pairs.emplace_back(d2, b, t);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  JunctionMapScore score;
  score.built = built.size();
  score.truth = truth.size();
  std::vector<bool> built_taken(built.size(), false), truth_taken(truth.size(), false);
  for (const auto& [d2, b, t] : pairs) {
    if (built_taken[b] || truth_taken[t]) continue;
    built_taken[b] = truth_taken[t] = true;
    score.matches.emplace_back(b, t);
    const auto true_type = static_cast<size_t>(truth[t].type), built_type = static_cast<size_t>(built[b].type);
    if (true_type < kJunctionTypes && built_type < kJunctionTypes) ++score.confusion[true_type][built_type];
    score.typed += truth[t].type == built[b].type ? 1 : 0;
  }
  score.matched = score.matches.size();
  score.precision = Ratio(score.matched, score.built);
  score.recall = Ratio(score.matched, score.truth);
  score.type_accuracy = Ratio(score.typed, score.matched);
  score.typed_recall = Ratio(score.typed, score.truth);
  return score;
}

std::string JunctionMapSummary(const JunctionMapScore& score) {
  return std::to_string(score.truth) + " true junctions, " + std::to_string(score.built) + " built, " +
         std::to_string(score.matched) + " matched within the radius (" + std::to_string(score.typed) +
         " of the right type), " + std::to_string(score.built - score.matched) + " spurious";
}

}  // namespace placegraph::eval
