#include "client/eval/daemon_map_reader.h"

#include <algorithm>
#include <tuple>

#include "client/map_layer_query.h"
#include "service/core/listed_place_layer.h"

namespace placegraph::eval {

Result<DaemonMap> ReadDaemonMap(Client& client, const std::string& map_id) {
  auto layer = QueryMapLayer(client, map_id);
  if (!layer.ok()) return layer.status();
  DaemonMap result;
  result.keyframes = std::move(layer->keyframes);
  result.places = std::move(layer->places);
  std::sort(result.keyframes.begin(), result.keyframes.end(),
            [](const core::KeyframeInfo& a, const core::KeyframeInfo& b) {
              return std::tie(a.stamp_ns, a.robot_id, a.keyframe_id) <
                     std::tie(b.stamp_ns, b.robot_id, b.keyframe_id);
            });

  const core::ListedPlaceLayer listed(result.places);
  for (const core::KeyframeInfo& k : result.keyframes) {
    if (k.place_id != 0) result.map.place_of[{k.robot_id, k.keyframe_id}] = listed.Live(k.place_id);
  }
  for (const core::PlaceInfo& p : result.places) {
    if (p.merged_into_id == 0) result.map.category_of[p.place_id] = p.category;
  }
  result.map.edges = listed.LiveEdges();
  return result;
}

std::vector<core::KeyframeRef> KeyframeOrder(const DaemonMap& map) {
  std::vector<core::KeyframeRef> order;
  order.reserve(map.keyframes.size());
  for (const core::KeyframeInfo& k : map.keyframes) order.push_back({k.robot_id, k.keyframe_id});
  return order;
}

}  // namespace placegraph::eval
