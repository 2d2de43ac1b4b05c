// The k best paths found so far, in one total order (W, then junction ids, then edge ids), so
// the path search and the enumerator give the same top-k even when weights tie.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_RANKED_PATHS_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_RANKED_PATHS_H_

#include <cstdint>
#include <limits>
#include <vector>

#include "service/mapping/localization/localization_map.h"

namespace placegraph::mapping::localization {

struct RankedPath {
  std::vector<uint32_t> edges;  // directed edges, one per observed segment
  double weight = 0;            // W
};

// The path's junction ids in travel order: the first edge's start, then every edge's end.
std::vector<uint64_t> JunctionIds(const LocalizationMap& map, const std::vector<uint32_t>& edges);

class RankedPaths {
 public:
  RankedPaths(const LocalizationMap& map, size_t k) : map_(map), k_(k) {}

  // Keeps `path` when it is among the k best so far.
  void Offer(RankedPath path);
  // The weight a path must reach to be kept: the k-th best's, or -inf while fewer than k.
  double threshold() const {
    return paths_.size() < k_ ? -std::numeric_limits<double>::infinity() : paths_.back().weight;
  }
  // Best first.
  const std::vector<RankedPath>& paths() const { return paths_; }

 private:
  bool Before(const RankedPath& a, const RankedPath& b) const;

  const LocalizationMap& map_;
  size_t k_;
  std::vector<RankedPath> paths_;  // sorted, best first, at most k
};

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_RANKED_PATHS_H_
