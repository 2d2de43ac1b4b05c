#include "service/daemon/localize_handler.h"

#include <cassert>

#include "service/core/log.h"
#include "service/daemon/junctions_handler.h"
#include "service/mapping/localization/edge_localizability.h"
#include "service/mapping/localization/separation_update.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::daemon {
namespace {

namespace localization = mapping::localization;
using core::LocalizeError;

core::LocalizeReply Failure(LocalizeError error, Status status) {
  core::LocalizeReply reply;
  reply.error = error;
  reply.status = std::move(status);
  return reply;
}

// What a reply can hold (the IDL's bounds), checked before any search so an answer never fails
// on its way out.
core::LocalizeReply CheckFits(const core::LocalizeRequest& request) {
  // A path of n steps names at most n + 1 junctions (α_0 when the first node was missed).
  if (request.steps.size() + 1 > transport::idl::kMaxPathJunctions) {
    return Failure(LocalizeError::kTooLong,
                   InvalidArgument("a path of " + std::to_string(request.steps.size()) + " steps is longer than a reply holds (" +
                                   std::to_string(transport::idl::kMaxPathJunctions - 1) + ")"));
  }
  if (request.max_hypotheses > transport::idl::kMaxHypotheses) {
    return Failure(LocalizeError::kBadRequest,
                   InvalidArgument("max_hypotheses " + std::to_string(request.max_hypotheses) +
                                   " is more than a reply holds (" + std::to_string(transport::idl::kMaxHypotheses) + ")"));
  }
  return {};
}

}  // namespace

LocalizeHandler::LocalizeHandler(storage::MapStoreInterface* store, localization::PathLocalizerOptions options)
    : store_(store), options_(std::move(options)) {
  assert(options_.Validate().ok());
}

void LocalizeHandler::OnMapEvent(const core::MapEvent& event) {
  // Place edges come as kEdge too; telling them from corridor edges needs the store, which a
  // rebuild reads anyway.
  if (event.entity == core::EntityKind::kJunction || event.entity == core::EntityKind::kEdge) {
    LayerOf(event.map_id).stale = true;
  }
}

void LocalizeHandler::OnPriorLayerReplaced(const std::string& map_id) { LayerOf(map_id).stale = true; }

LocalizeHandler::MapLayer& LocalizeHandler::LayerOf(const std::string& map_id) {
  std::lock_guard<std::mutex> lock(maps_mutex_);
  auto& layer = maps_[map_id];
  if (!layer) layer = std::make_unique<MapLayer>();
  return *layer;
}

Result<std::shared_ptr<const localization::LocalizationMap>> LocalizeHandler::Current(const std::string& map_id) {
  MapLayer& layer = LayerOf(map_id);
  std::lock_guard<std::mutex> lock(layer.mutex);
  // Cleared before the read: an event during it marks the map again for the next query.
  if (layer.stale.exchange(false) || !layer.map) {
    Result<storage::StoredJunctionLayer> stored = ListJunctionLayerWithPrior(*store_, map_id);
    if (!stored.ok()) {
      layer.stale = true;
      return stored.status();
    }
    layer.map = localization::BuildLocalizationMap(stored->junctions, stored->edges, stored->edge_objects);
    PG_LOG(kInfo) << "localization map of map " << map_id << ": " << stored->junctions.size() << " junctions, "
                  << stored->edges.size() << " corridor edges, " << stored->edge_objects.size() << " edge objects";
  }
  return layer.map;
}

core::LocalizeReply LocalizeHandler::Handle(const core::LocalizeRequest& request) {
  Result<std::shared_ptr<const localization::LocalizationMap>> map = Current(request.map_id);
  if (!map.ok()) {
    if (map.status().code() == ErrorCode::kNotFound) {
      return Failure(LocalizeError::kUnknownMap, NotFound("unknown map '" + request.map_id + "'"));
    }
    return Failure(LocalizeError::kNone, map.status());
  }
  if (localization::JunctionCount(**map) == 0) {
    return Failure(LocalizeError::kNoJunctionLayer,
                   FailedPrecondition("map '" + request.map_id +
                                      "' has no junction layer yet (robots have not driven it and no grid was imported)"));
  }
  if (core::LocalizeReply refused = CheckFits(request); refused.error != LocalizeError::kNone) return refused;
  core::LocalizeReply reply = localization::LocalizePath(**map, request, options_);
  if (reply.error != LocalizeError::kNone && reply.status.ok()) reply.status = InvalidArgument("localize refused the path");
  if (reply.hypotheses.size() > transport::idl::kMaxHypotheses) reply.hypotheses.resize(transport::idl::kMaxHypotheses);
  return reply;
}

Result<std::shared_ptr<const LocalizeHandler::Separations>> LocalizeHandler::EdgeSeparations(const std::string& map_id) {
  Result<std::shared_ptr<const localization::LocalizationMap>> map = Current(map_id);
  if (!map.ok()) return map.status();
  MapLayer& layer = LayerOf(map_id);
  std::lock_guard<std::mutex> lock(layer.separations_mutex);
  if (layer.separations_of != *map) {
    // After a change only the edges it can reach are localized again (separation_update.h).
    layer.separations = std::make_shared<const Separations>(
        layer.separations ? localization::UpdateEdgeSeparations(*layer.separations_of, **map, *layer.separations, options_)
                          : localization::EdgeSeparations(**map, options_));
    layer.separations_of = *map;
  }
  return layer.separations;
}

}  // namespace placegraph::daemon
