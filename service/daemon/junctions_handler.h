// Answers the `junctions` service (`placegraph junctions`): a map's junctions and the corridor
// edges between them, as the store last committed them. Daemon serves it from transport threads.
#ifndef PLACEGRAPH_SERVICE_DAEMON_JUNCTIONS_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_JUNCTIONS_HANDLER_H_

#include "service/core/queries.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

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
