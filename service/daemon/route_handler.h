// Answers the `route` service (`placegraph route`): keeps each map's route graph, loaded from the
// store on the map's first route and then updated from the map's events, never rebuilt per query.
// Daemon feeds it every map event it publishes and serves it from transport threads.
#ifndef PLACEGRAPH_SERVICE_DAEMON_ROUTE_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_ROUTE_HANDLER_H_

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <unordered_map>

#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/mapping/routing/route_graph.h"
#include "service/mapping/routing/route_options.h"
#include "service/mapping/routing/route_search.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

class RouteHandler {
 public:
  // Per corridor edge id of a map, how well a traversal of it localizes (the localize handler's
  // EdgeSeparations); kNotFound: no such map.
  using SeparationSource =
      std::function<Result<std::shared_ptr<const std::unordered_map<uint64_t, double>>>(const std::string& map_id)>;

  // `store` outlives the handler; `options` must validate (asserted). Without `separations`,
  // `--cost localizable` is refused with kCostUnavailable.
  RouteHandler(storage::MapStoreInterface* store, mapping::routing::RouteOptions options = {},
               SeparationSource separations = nullptr);

  // Notes the place, junction or edge an event names; the map's next route reads it from the
  // store first. Cheap, thread-safe (the mapping workers call it after each commit).
  void OnMapEvent(const core::MapEvent& event);
  // The map's prior junction layer was replaced (placegraph import-grid): its next route reads
  // the whole map again, the prior folded into the online junction layer. Thread-safe.
  void OnPriorLayerReplaced(const std::string& map_id);
  // The map's per-robot restrictions or learned traversal times changed (the edge handler): its
  // next route reads them again. Blocked states come as edge events (OnMapEvent). Thread-safe.
  void OnEdgeNotesChanged(const std::string& map_id);

  // The cheapest route, its directions, or a RouteError with the status (README "Routes").
  // Thread-safe: routes of one map take turns, maps do not wait for each other.
  core::RouteReply Handle(const core::RouteRequest& request);

 private:
  struct MapRoutes {
    std::mutex mutex;
    bool loaded = false;
    std::atomic<bool> reload{false};  // set by OnPriorLayerReplaced
    std::atomic<bool> notes_stale{true};  // set by OnEdgeNotesChanged
    std::map<std::string, std::set<uint64_t>> restricted;  // robot -> edge ids it may not use
    std::map<uint64_t, double> mean_time_s;  // edge id -> learned mean traversal time
    mapping::routing::RouteGraph graph;
    mapping::routing::RouteSearch search;
  };
  struct Pending {
    std::set<uint64_t> places, junctions, edges;
  };
  MapRoutes& RoutesOf(const std::string& map_id);
  // Reads the whole map once. kNotFound: no such map.
  Status Load(const std::string& map_id, MapRoutes& routes);
  // Reads the map's restrictions and traversal times again. Errors: the store's.
  Status LoadNotes(const std::string& map_id, MapRoutes& routes);
  // Applies what events named since the last route. Errors: the store's.
  Status ApplyPending(const std::string& map_id, MapRoutes& routes);
  core::RouteReply Route(const core::RouteRequest& request, MapRoutes& routes);

  storage::MapStoreInterface* const store_;
  const mapping::routing::RouteOptions options_;
  const SeparationSource separations_;
  std::mutex maps_mutex_;
  std::map<std::string, std::unique_ptr<MapRoutes>> maps_;
  std::mutex pending_mutex_;
  std::map<std::string, Pending> pending_;
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_ROUTE_HANDLER_H_
