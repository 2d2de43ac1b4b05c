#include "client/map_layer_query.h"

namespace placegraph {
namespace {

constexpr uint32_t kPageSize = 4096;  // sequence<KeyframeInfo, 4096> in the IDL: one reply at most

// The client hands an answered error back either as its result or inside the reply.
Status AnswerStatus(const Result<core::MapQueryReply>& answer) {
  return answer.ok() ? answer->status : answer.status();
}

}  // namespace

Result<core::MapQueryReply> QueryAllPlaces(Client& client, const std::string& map_id) {
  core::MapQueryReply all;
  uint64_t after_id = 0;
  while (true) {
    Result<core::MapQueryReply> page = client.ListPlaces(map_id, after_id);
    if (Status s = AnswerStatus(page); !s.ok()) return s;
    if (page->places.empty()) break;
    after_id = page->places.back().place_id;
    all.places.insert(all.places.end(), page->places.begin(), page->places.end());
  }
  return all;
}

Result<core::MapQueryReply> QueryMapLayer(Client& client, const std::string& map_id) {
  // Places first: an unknown map fails here with the daemon's own message.
  Result<core::MapQueryReply> places = QueryAllPlaces(client, map_id);
  if (Status s = AnswerStatus(places); !s.ok()) return s;
  Result<core::MapQueryReply> status = client.GetStatus();
  if (Status s = AnswerStatus(status); !s.ok()) return s;
  core::MapQueryReply layer;
  layer.places = std::move(places->places);
  for (const core::RobotStatus& robot : status->robots) {
    if (robot.map_id != map_id) continue;
    // Pages of one reply each, newest first, each naming the lowest id it holds as the next bound.
    std::vector<std::vector<core::KeyframeInfo>> pages;
    uint64_t before_id = 0;
    while (true) {
      Result<core::MapQueryReply> page = client.TailKeyframes(map_id, robot.robot_id, kPageSize, before_id);
      if (Status s = AnswerStatus(page); !s.ok()) return s;
      if (page->keyframes.empty()) break;
      before_id = page->keyframes.front().keyframe_id;  // oldest first within a page
      pages.push_back(std::move(page->keyframes));
      // An empty page ends it: the daemon may cap a page below kPageSize.
      if (before_id <= 1) break;
    }
    for (auto it = pages.rbegin(); it != pages.rend(); ++it) {
      layer.keyframes.insert(layer.keyframes.end(), it->begin(), it->end());
    }
  }
  return layer;
}

}  // namespace placegraph
