#include "service/daemon/junctions_handler.h"

#include <algorithm>

#include "service/transport/wire_bounds.h"

namespace placegraph::daemon {

core::JunctionsReply JunctionsHandler::Handle(const core::JunctionsRequest& request) const {
  core::JunctionsReply reply;
  Result<storage::StoredJunctionLayer> layer = store_->ListJunctionLayer(request.map_id);
  if (!layer.ok()) {
    reply.status = layer.status();
    return reply;
  }
  reply.junction_count = static_cast<uint32_t>(layer->junctions.size());
  reply.edge_count = static_cast<uint32_t>(layer->edges.size());
  layer->junctions.resize(std::min(layer->junctions.size(), transport::idl::kMaxJunctions));
  layer->edges.resize(std::min(layer->edges.size(), transport::idl::kMaxCorridorEdges));
  reply.junctions = std::move(layer->junctions);
  reply.edges = std::move(layer->edges);
  return reply;
}

}  // namespace placegraph::daemon
