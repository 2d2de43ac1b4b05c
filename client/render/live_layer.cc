#include "client/render/live_layer.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace placegraph::render {
namespace {

uint64_t LivePlace(const std::map<uint64_t, uint64_t>& merged_into, uint64_t id) {
  for (size_t hops = 0; hops <= merged_into.size(); ++hops) {
    auto it = merged_into.find(id);
    if (it == merged_into.end() || it->second == 0) return id;
    id = it->second;
  }
  return id;
}

}  // namespace

LiveLayer MakeLiveLayer(const std::vector<core::KeyframeInfo>& keyframes, const std::vector<core::PlaceInfo>& places) {
  std::map<uint64_t, uint64_t> merged_into;
  for (const core::PlaceInfo& p : places) merged_into[p.place_id] = p.merged_into_id;
  LiveLayer layer;
  std::vector<const core::KeyframeInfo*> ordered;
  for (const core::KeyframeInfo& k : keyframes) ordered.push_back(&k);
  std::sort(ordered.begin(), ordered.end(), [](const core::KeyframeInfo* a, const core::KeyframeInfo* b) {
    return std::tie(a->robot_id, a->keyframe_id) < std::tie(b->robot_id, b->keyframe_id);
  });
  for (const core::KeyframeInfo* k : ordered) {
    layer.keyframes.push_back({k->robot_id, k->pose.translation.head<2>(),
                               k->place_id == 0 ? 0 : LivePlace(merged_into, k->place_id),
                               k->tracking == core::TrackingState::kRelocalized});
  }
  std::set<std::pair<uint64_t, uint64_t>> edges;
  for (const core::PlaceInfo& p : places) {
    if (p.merged_into_id != 0) continue;
    ++layer.live_places;
    for (uint64_t n : p.neighbours) {
      const uint64_t other = LivePlace(merged_into, n);
      if (other != p.place_id) edges.insert(std::minmax(p.place_id, other));
    }
  }
  layer.edges.assign(edges.begin(), edges.end());
  return layer;
}

}  // namespace placegraph::render
