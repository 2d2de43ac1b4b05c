// Answers the `junctions` service (`placegraph junctions`): a map's junctions and the corridor
// edges between them, as the store last committed them, its prior folded in. Daemon serves it from transport threads.
#ifndef PLACEGRAPH_SERVICE_DAEMON_JUNCTIONS_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_JUNCTIONS_HANDLER_H_

#include <optional>
#include <string>

#include "service/core/queries.h"
#include "service/core/status.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

// The map's junction layer as clients see it: the online layer with its prior (placegraph
// import-grid) folded in by mapping::grid_forks::MergePriorLayer (priors confirmed, contradicted
// or not yet seen). Routes and localization read this, so a prior answers before any robot drove.
// kNotFound: no such map; the store's errors.
Result<storage::StoredJunctionLayer> ListJunctionLayerWithPrior(storage::MapStoreInterface& store,
                                                                const std::string& map_id);

// One edge of the map as routes and `placegraph edge` see it: a stored row (MapStoreInterface::
// LoadEdge), or else a prior corridor (ids from core::kPriorIdBase) with its ends as the merge
// above re-points them, blocked as edge_states says. nullopt: neither. The store's errors.
Result<std::optional<storage::StoredEdge>> LoadEdgeWithPrior(storage::MapStoreInterface& store,
                                                             const std::string& map_id, uint64_t edge_id);

class JunctionsHandler {
 public:
  // `store` outlives the handler.
  explicit JunctionsHandler(storage::MapStoreInterface* store) : store_(store) {}

  // The first transport::idl::kMaxJunctions junctions and kMaxCorridorEdges edges by id, with the
  // counts of all. Thread-safe. Errors in the reply: kNotFound for an unknown map, the store's.
  core::JunctionsReply Handle(const core::JunctionsRequest& request) const;

 private:
  storage::MapStoreInterface* const store_;
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_JUNCTIONS_HANDLER_H_
