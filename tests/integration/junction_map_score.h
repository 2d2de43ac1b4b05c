// A junction map against the generated building's true junctions: each true junction matched to
// the nearest unmatched found one within a radius (greedy by distance), the matches' types
// compared. The fleet junction test prints and checks it.
#ifndef PLACEGRAPH_TESTS_INTEGRATION_JUNCTION_MAP_SCORE_H_
#define PLACEGRAPH_TESTS_INTEGRATION_JUNCTION_MAP_SCORE_H_

#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "client/sim/building_generator.h"
#include "service/core/junction_graph.h"
#include "service/core/queries.h"

namespace placegraph::testing {

struct JunctionMapScore {
  size_t truth = 0;        // true junctions
  size_t found = 0;        // junctions in the map
  size_t matched = 0;      // true junctions with a found one within the radius
  size_t right_type = 0;   // ... of the same type
  size_t spurious() const { return found - matched; }
  std::string Summary() const {
    char text[160];
    std::snprintf(text, sizeof text, "%zu true junctions, %zu found, %zu matched within radius (%zu of the right type), %zu spurious",
                  truth, found, matched, right_type, spurious());
    return text;
  }
};

inline JunctionMapScore ScoreJunctionMap(const std::vector<sim::GeneratedJunction>& truth,
                                         const std::vector<core::JunctionInfo>& found, double radius_m) {
  std::vector<std::tuple<double, size_t, size_t>> pairs;  // distance, truth, found
  for (size_t t = 0; t < truth.size(); ++t) {
    for (size_t f = 0; f < found.size(); ++f) {
      const double d = (truth[t].position - Eigen::Vector2d(found[f].x, found[f].y)).norm();
      if (d <= radius_m) pairs.emplace_back(d, t, f);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> truth_used(truth.size()), found_used(found.size());
  JunctionMapScore score{truth.size(), found.size(), 0, 0};
  for (const auto& [d, t, f] : pairs) {
    if (truth_used[t] || found_used[f]) continue;
    truth_used[t] = found_used[f] = true;
    ++score.matched;
    if (truth[t].type == found[f].type) ++score.right_type;
  }
  return score;
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_INTEGRATION_JUNCTION_MAP_SCORE_H_
