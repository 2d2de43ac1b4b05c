// Which maps were restored from a snapshot (placegraph import): the import writes a marker as the
// map's first mapping log entry, and the daemon, seeing it, never remaps the map (README "Exports").
#ifndef PLACEGRAPH_SERVICE_DAEMON_IMPORTED_MAP_H_
#define PLACEGRAPH_SERVICE_DAEMON_IMPORTED_MAP_H_

#include <optional>
#include <string>
#include <string_view>

#include "service/core/status.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

// The marker's robot id: mapping logs its flushes naming no robot, so no robot's samples can make
// an entry equal to the marker.
inline constexpr std::string_view kImportMarkerRobot = "placegraph import";

// The mapping log entry that marks a map imported from a snapshot of `source_map` (a flush, which
// a replay would take harmlessly; the source is its matched robot id).
storage::MappingLogEntry ImportMarker(const std::string& source_map);

// The map a snapshot of which `map_id` was imported from, when its mapping log opens with the
// import marker; nullopt for a map robots mapped. Errors: the store's.
Result<std::optional<std::string>> ImportedFrom(storage::MapStoreInterface& store, const std::string& map_id);

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_IMPORTED_MAP_H_
