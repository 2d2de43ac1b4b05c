#include "client/eval/daemon_map_reader.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace placegraph::eval {
namespace {

constexpr uint32_t kMaxListed = 4096;  // sequence<KeyframeInfo, 4096> in the IDL

// The live place `id` ended in, following merged_into_id; bounded against a merge cycle.
uint64_t Live(const std::map<uint64_t, uint64_t>& merged_into, uint64_t id) {
  for (size_t hops = 0; hops <= merged_into.size(); ++hops) {
    auto it = merged_into.find(id);
    if (it == merged_into.end() || it->second == 0) return id;
    id = it->second;
  }
  return id;
}

}  // namespace

Result<DaemonMap> ReadDaemonMap(Client& client, const std::string& map_id) {
  auto status = client.GetStatus();
  if (!status.ok()) return status.status();
  DaemonMap result;
  for (const core::RobotStatus& robot : status->robots) {
    if (robot.map_id != map_id) continue;
    if (robot.keyframes_stored > kMaxListed) {
      return FailedPrecondition("robot '" + robot.robot_id + "' holds " + std::to_string(robot.keyframes_stored) +
                                " keyframes in map '" + map_id + "'; a keyframe list carries at most " +
                                std::to_string(kMaxListed));
    }
    auto listed = client.TailKeyframes(map_id, robot.robot_id, kMaxListed);
    if (!listed.ok()) return listed.status();
    result.keyframes.insert(result.keyframes.end(), listed->keyframes.begin(), listed->keyframes.end());
  }
  std::sort(result.keyframes.begin(), result.keyframes.end(),
            [](const core::KeyframeInfo& a, const core::KeyframeInfo& b) {
              return std::tie(a.stamp_ns, a.robot_id, a.keyframe_id) <
                     std::tie(b.stamp_ns, b.robot_id, b.keyframe_id);
            });

  core::MapQueryRequest request;
  request.kind = core::MapQueryKind::kListPlaces;
  request.map_id = map_id;
  auto places = client.MapQuery(request);
  if (!places.ok()) return places.status();
  result.places = std::move(places->places);

  std::map<uint64_t, uint64_t> merged_into;
  for (const core::PlaceInfo& p : result.places) merged_into[p.place_id] = p.merged_into_id;
  for (const core::KeyframeInfo& k : result.keyframes) {
    if (k.place_id != 0) result.map.place_of[{k.robot_id, k.keyframe_id}] = Live(merged_into, k.place_id);
  }
  std::set<std::pair<uint64_t, uint64_t>> edges;
  for (const core::PlaceInfo& p : result.places) {
    if (p.merged_into_id != 0) continue;
    result.map.category_of[p.place_id] = p.category;
    for (uint64_t n : p.neighbours) {
      const uint64_t other = Live(merged_into, n);
      if (other != p.place_id) edges.insert(std::minmax(p.place_id, other));
    }
  }
  result.map.edges.assign(edges.begin(), edges.end());
  return result;
}

std::vector<core::KeyframeRef> KeyframeOrder(const DaemonMap& map) {
  std::vector<core::KeyframeRef> order;
  order.reserve(map.keyframes.size());
  for (const core::KeyframeInfo& k : map.keyframes) order.push_back({k.robot_id, k.keyframe_id});
  return order;
}

}  // namespace placegraph::eval
