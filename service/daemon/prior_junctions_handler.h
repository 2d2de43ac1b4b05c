// Answers the `import_prior` service (`placegraph import-grid`): checks a building's prior
// junction layer and stores it as the map's prior, creating the map when missing. Daemon serves
// it from transport threads.
#ifndef PLACEGRAPH_SERVICE_DAEMON_PRIOR_JUNCTIONS_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_PRIOR_JUNCTIONS_HANDLER_H_

#include <atomic>
#include <cstdint>

#include "service/core/queries.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

// What a request must hold to be stored; INVALID_ARGUMENT names the first broken rule (an
// empty map id, a type other than END/T/L/CROSS, a coordinate, length or width that is not
// finite or out of range, a corridor whose ends are not two different junctions of the request).
Status CheckPriorRequest(const core::ImportPriorRequest& request);

class PriorJunctionsHandler {
 public:
  // `store` outlives the handler.
  explicit PriorJunctionsHandler(storage::MapStoreInterface* store) : store_(store) {}

  // Stores the prior (replacing the map's earlier one) and replies with what was stored.
  // Thread-safe. Errors in the reply: CheckPriorRequest's (nothing stored, counted in rejected()),
  // the store's.
  core::ImportPriorReply Handle(const core::ImportPriorRequest& request);

  uint64_t rejected() const { return rejected_.load(); }

 private:
  storage::MapStoreInterface* const store_;
  std::atomic<uint64_t> rejected_{0};
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_PRIOR_JUNCTIONS_HANDLER_H_
