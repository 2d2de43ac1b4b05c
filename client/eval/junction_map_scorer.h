// Scores a junction map against the true junctions: each built junction matched to at most one
// true junction within a radius, nearest pairs first; precision, recall and type accuracy.
// placegraph-eval junctions and the junction-map tests call it with the daemon's junctions.
#ifndef PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_SCORER_H_
#define PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_SCORER_H_

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::eval {

// A junction as the scorer sees it: where, and which type (END, T, L or CROSS).
struct JunctionPoint {
  core::JunctionType type = core::JunctionType::kNone;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // map metres
};

struct JunctionMapScorerOptions {
  double match_radius_m = 1.5;  // a built junction farther than this from every true one is spurious

  // Names the broken rule: radius > 0.
  Status Validate() const;
};

inline constexpr size_t kJunctionTypes = 5;  // core::JunctionType values, NONE to CROSS

struct JunctionMapScore {
  size_t built = 0;     // junctions in the map
  size_t truth = 0;     // true junctions
  size_t matched = 0;   // pairs within the radius (one-to-one)
  size_t typed = 0;     // matched pairs of the same type
  double precision = 0.0;      // matched / built (0 when nothing was built)
  double recall = 0.0;         // matched / truth (0 when there is no true junction)
  double type_accuracy = 0.0;  // typed / matched (0 when nothing matched)
  double typed_recall = 0.0;   // typed / truth: true junctions found with the right type
  std::vector<std::pair<size_t, size_t>> matches;  // (built index, truth index), nearest first
  // confusion[true type][built type] over the matched pairs (core::JunctionType as index).
  std::array<std::array<size_t, kJunctionTypes>, kJunctionTypes> confusion{};
};

// Every (built, true) pair within the radius, sorted by distance (ties by built then true index),
// taken greedily when neither side is taken yet: nearest first, one-to-one. Types do not take part
// in the matching; they are scored on the matched pairs. INVALID_ARGUMENT when the options do not
// validate.
Result<JunctionMapScore> ScoreJunctionMap(const std::vector<JunctionPoint>& built,
                                          const std::vector<JunctionPoint>& truth,
                                          const JunctionMapScorerOptions& options);

// "9 true junctions, 21 built, 5 matched within the radius (5 of the right type), 16 spurious".
std::string JunctionMapSummary(const JunctionMapScore& score);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_SCORER_H_
