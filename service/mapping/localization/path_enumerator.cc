#include "service/mapping/localization/path_enumerator.h"

#include "service/mapping/localization/step_evaluation.h"

namespace placegraph::mapping::localization {
namespace {

// Depth-first over every continuation of `edges`; scores each complete path.
void Extend(const LocalizationMap& map, const ObservedPath& path, const PathLocalizerOptions& options,
            std::vector<uint32_t>& edges, RankedPaths& best) {
  if (edges.size() == path.segments.size()) {
    const double w = ScorePath(map, path, edges, options);
    if (w >= best.threshold()) best.Offer({edges, w});
    return;
  }
  const uint32_t last = edges.back();
  const ObservedSegment& next = path.segments[edges.size()];
  for (uint32_t e : map.outgoing(map.edges()[last].to)) {
    if (!LengthFits(next, map.edges()[e].length_m, options)) continue;
    if (!TurnFits(map, last, e, path.segments[edges.size() - 1].turn_at_end_rad, options)) continue;
    edges.push_back(e);
    Extend(map, path, options, edges, best);
    edges.pop_back();
  }
}

}  // namespace

std::vector<RankedPath> EnumerateBestPaths(const LocalizationMap& map, const ObservedPath& path, size_t k,
                                           const PathLocalizerOptions& options) {
  RankedPaths best(map, k);
  std::vector<uint32_t> edges;
  for (uint32_t e = 0; e < map.edges().size(); ++e) {
    if (!LengthFits(path.segments.front(), map.edges()[e].length_m, options)) continue;
    edges.assign(1, e);
    Extend(map, path, options, edges, best);
  }
  return best.paths();
}

}  // namespace placegraph::mapping::localization
