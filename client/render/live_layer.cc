#include "client/render/live_layer.h"

#include <algorithm>
#include <tuple>

#include "service/core/listed_place_layer.h"

namespace placegraph::render {
LiveLayer MakeLiveLayer(const std::vector<core::KeyframeInfo>& keyframes, const std::vector<core::PlaceInfo>& places) {
  const core::ListedPlaceLayer listed(places);
  LiveLayer layer;
  std::vector<const core::KeyframeInfo*> ordered;
  for (const core::KeyframeInfo& k : keyframes) ordered.push_back(&k);
  std::sort(ordered.begin(), ordered.end(), [](const core::KeyframeInfo* a, const core::KeyframeInfo* b) {
    return std::tie(a->robot_id, a->keyframe_id) < std::tie(b->robot_id, b->keyframe_id);
  });
  for (const core::KeyframeInfo* k : ordered) {
    layer.keyframes.push_back({k->robot_id, k->pose.translation.head<2>(),
                               listed.Live(k->place_id),
                               k->tracking == core::TrackingState::kRelocalized});
  }
  layer.edges = listed.LiveEdges();
  layer.live_places = listed.live_count();
  return layer;
}

}  // namespace placegraph::render
