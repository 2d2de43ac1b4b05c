#include "service/mapping/localization/ranked_paths.h"

#include <algorithm>

namespace placegraph::mapping::localization {

std::vector<uint64_t> JunctionIds(const LocalizationMap& map, const std::vector<uint32_t>& edges) {
  std::vector<uint64_t> ids;
  if (edges.empty()) return ids;
  ids.push_back(map.junctions()[map.edges()[edges.front()].from].id);
  for (uint32_t e : edges) ids.push_back(map.junctions()[map.edges()[e].to].id);
  return ids;
}

bool RankedPaths::Before(const RankedPath& a, const RankedPath& b) const {
  if (a.weight != b.weight) return a.weight > b.weight;
  const std::vector<uint64_t> ja = JunctionIds(map_, a.edges), jb = JunctionIds(map_, b.edges);
  if (ja != jb) return ja < jb;
  // Parallel corridors between the same junctions: the stored edge ids decide.
  for (size_t i = 0; i < a.edges.size() && i < b.edges.size(); ++i) {
    if (a.edges[i] != b.edges[i]) return map_.edges()[a.edges[i]].edge_id < map_.edges()[b.edges[i]].edge_id;
  }
  return a.edges.size() < b.edges.size();
}

void RankedPaths::Offer(RankedPath path) {
  if (k_ == 0) return;
  if (paths_.size() == k_ && !Before(path, paths_.back())) return;
  auto at = std::upper_bound(paths_.begin(), paths_.end(), path,
                             [this](const RankedPath& x, const RankedPath& y) { return Before(x, y); });
  paths_.insert(at, std::move(path));
  if (paths_.size() > k_) paths_.pop_back();
}

}  // namespace placegraph::mapping::localization
