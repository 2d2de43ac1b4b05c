#include <algorithm>
#include <tuple>

#include "service/mapping/edge_objects/track_association_interface.h"

namespace placegraph::mapping::edge_objects {

std::vector<std::pair<size_t, size_t>> GreedyPairs(size_t tracks, size_t detections,
                                                   const std::function<std::optional<double>(size_t, size_t)>& cost) {
  std::vector<std::tuple<double, size_t, size_t>> candidates;
  for (size_t t = 0; t < tracks; ++t) {
    for (size_t d = 0; d < detections; ++d) {
      if (std::optional<double> c = cost(t, d)) candidates.emplace_back(*c, t, d);
    }
  }
  std::sort(candidates.begin(), candidates.end());  // ties by index: the same input, the same pairs
  std::vector<bool> track_taken(tracks), detection_taken(detections);
  std::vector<std::pair<size_t, size_t>> pairs;
  for (const auto& [c, t, d] : candidates) {
    if (track_taken[t] || detection_taken[d]) continue;
    track_taken[t] = detection_taken[d] = true;
    pairs.emplace_back(t, d);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace placegraph::mapping::edge_objects
