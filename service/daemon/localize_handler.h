// Answers the `localize` service (`placegraph localize`): keeps one LocalizationMap per map, built
// from the store's junction layer (its prior folded in) on the map's first query and again only
// after map events said the layer changed, never per query. Daemon feeds it map events and serves
// it from transport threads.
#ifndef PLACEGRAPH_SERVICE_DAEMON_LOCALIZE_HANDLER_H_
#define PLACEGRAPH_SERVICE_DAEMON_LOCALIZE_HANDLER_H_

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include "service/core/queries.h"
#include "service/core/service_messages.h"
#include "service/mapping/localization/path_localizer.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

class LocalizeHandler {
 public:
  // `store` outlives the handler; `options` must validate (asserted).
  LocalizeHandler(storage::MapStoreInterface* store, mapping::localization::PathLocalizerOptions options = {});

  // A junction or edge event makes the map's next query rebuild its LocalizationMap from the
  // store. Cheap, thread-safe (the mapping workers call it after each commit).
  void OnMapEvent(const core::MapEvent& event);
  // The map's prior junction layer was replaced (placegraph import-grid). Thread-safe.
  void OnPriorLayerReplaced(const std::string& map_id);

  // The paths best first, or a LocalizeError with the status (README "Localize"): kUnknownMap,
  // kNoJunctionLayer, kTooLong or kBadRequest for what no reply can hold, and LocalizePath's own.
  // Thread-safe: queries of one map share its LocalizationMap and run side by side.
  core::LocalizeReply Handle(const core::LocalizeRequest& request);

  // Per corridor edge id, how well a traversal of it localizes (edge_localizability.h) on the
  // map's current layer: computed once per layer (after a change, only the edges it can reach), for
  // routes by `--cost localizable`. kNotFound:
  // no such map. Thread-safe.
  using Separations = std::unordered_map<uint64_t, double>;
  Result<std::shared_ptr<const Separations>> EdgeSeparations(const std::string& map_id);

 private:
  struct MapLayer {
    std::mutex mutex;                    // held while the map is (re)built
    std::atomic<bool> stale{true};       // set by events; the next query rebuilds
    std::shared_ptr<const mapping::localization::LocalizationMap> map;
    std::mutex separations_mutex;  // held while separations are computed
    std::shared_ptr<const mapping::localization::LocalizationMap> separations_of;  // the map they are of
    std::shared_ptr<const Separations> separations;
  };
  MapLayer& LayerOf(const std::string& map_id);
  // The map's current LocalizationMap, rebuilt first when stale. kNotFound: no such map.
  Result<std::shared_ptr<const mapping::localization::LocalizationMap>> Current(const std::string& map_id);

  storage::MapStoreInterface* const store_;
  const mapping::localization::PathLocalizerOptions options_;
  std::mutex maps_mutex_;
  std::map<std::string, std::unique_ptr<MapLayer>> maps_;
};

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_LOCALIZE_HANDLER_H_
