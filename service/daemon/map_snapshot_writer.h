// Writes a decoded map snapshot into the store as a new, imported map: the import handler calls
// it once the snapshot's last chunk came.
#ifndef PLACEGRAPH_SERVICE_DAEMON_MAP_SNAPSHOT_WRITER_H_
#define PLACEGRAPH_SERVICE_DAEMON_MAP_SNAPSHOT_WRITER_H_

#include <string>

#include "service/core/status.h"
#include "service/snapshot/map_snapshot.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

// Creates `map_id` and stores `snapshot` in it: the import marker naming the snapshot's map
// (imported_map.h; a snapshot of the new map names that map again), the keyframes
// (pose, stamp, tracking; no landmarks), then the place layer (places, place edges, each
// keyframe's place) and the junction layer, and waits for the commit. Keyframes are queued
// kKeyframesPerFlush at a time, so the store's queue bound holds for any snapshot. Errors:
// kAlreadyExists when the map exists (nothing written), else the store's. Blocked state,
// restrictions, traversal statistics and edge objects are not stored yet (README "Exports").
Status WriteImportedMap(storage::MapStoreInterface& store, const std::string& map_id,
                        const snapshot::MapSnapshot& snapshot);

inline constexpr size_t kKeyframesPerFlush = 10000;

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_MAP_SNAPSHOT_WRITER_H_
