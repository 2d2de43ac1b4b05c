#include "client/eval/daemon_junction_reader.h"

namespace placegraph::eval {

Result<std::vector<JunctionPoint>> ReadDaemonJunctions(Client& client, const std::string& map_id) {
  auto reply = client.GetJunctions(map_id);
  if (!reply.ok()) return reply.status();
  if (!reply->status.ok()) return reply->status;
  if (reply->junctions.size() < reply->junction_count) {
    return FailedPrecondition("map '" + map_id + "' has " + std::to_string(reply->junction_count) +
                              " junctions, one reply lists " + std::to_string(reply->junctions.size()));
  }
  std::vector<JunctionPoint> out;
  out.reserve(reply->junctions.size());
  for (const core::JunctionInfo& j : reply->junctions) out.push_back({j.type, Eigen::Vector2d(j.x, j.y)});
  return out;
}

}  // namespace placegraph::eval
