#include "service/core/listed_place_layer.h"

#include <algorithm>
#include <set>

namespace placegraph::core {

ListedPlaceLayer::ListedPlaceLayer(const std::vector<PlaceInfo>& places) : places_(places) {
  for (const PlaceInfo& p : places) merged_into_[p.place_id] = p.merged_into_id;
}

uint64_t ListedPlaceLayer::Live(uint64_t id) const {
  for (size_t hops = 0; id != 0 && hops <= merged_into_.size(); ++hops) {
    auto it = merged_into_.find(id);
    if (it == merged_into_.end() || it->second == 0) return id;
    id = it->second;
  }
  return id;
}

std::vector<std::pair<uint64_t, uint64_t>> ListedPlaceLayer::LiveEdges() const {
  std::set<std::pair<uint64_t, uint64_t>> edges;
  for (const PlaceInfo& p : places_) {
    if (p.merged_into_id != 0) continue;
    for (uint64_t n : p.neighbours) {
      const uint64_t other = Live(n);
      if (other != p.place_id && other != 0) edges.insert(std::minmax(p.place_id, other));
    }
  }
  return {edges.begin(), edges.end()};
}

size_t ListedPlaceLayer::live_count() const {
  return static_cast<size_t>(
      std::count_if(places_.begin(), places_.end(), [](const PlaceInfo& p) { return p.merged_into_id == 0; }));
}

}  // namespace placegraph::core
