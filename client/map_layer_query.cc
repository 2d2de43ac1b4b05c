#include "client/map_layer_query.h"

namespace placegraph {
namespace {

constexpr uint32_t kMaxListed = 4096;  // sequence<KeyframeInfo, 4096> in the IDL

// The client hands an answered error back either as its result or inside the reply.
Status AnswerStatus(const Result<core::MapQueryReply>& answer) {
  return answer.ok() ? answer->status : answer.status();
}

}  // namespace

Result<core::MapQueryReply> QueryMapLayer(Client& client, const std::string& map_id) {
  // Places first: an unknown map fails here with the daemon's own message.
  Result<core::MapQueryReply> places = client.ListPlaces(map_id);
  if (Status s = AnswerStatus(places); !s.ok()) return s;
  Result<core::MapQueryReply> status = client.GetStatus();
  if (Status s = AnswerStatus(status); !s.ok()) return s;
  core::MapQueryReply layer;
  layer.places = std::move(places->places);
  for (const core::RobotStatus& robot : status->robots) {
    if (robot.map_id != map_id) continue;
    if (robot.keyframes_stored > kMaxListed) {
      return FailedPrecondition("robot '" + robot.robot_id + "' holds " + std::to_string(robot.keyframes_stored) +
                                " keyframes in map '" + map_id + "'; one keyframe list carries at most " +
                                std::to_string(kMaxListed));
    }
    Result<core::MapQueryReply> listed = client.TailKeyframes(map_id, robot.robot_id, kMaxListed);
    if (Status s = AnswerStatus(listed); !s.ok()) return s;
    layer.keyframes.insert(layer.keyframes.end(), listed->keyframes.begin(), listed->keyframes.end());
  }
  return layer;
}

}  // namespace placegraph
