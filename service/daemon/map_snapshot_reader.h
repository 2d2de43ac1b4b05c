// Reads one map's whole place and junction layers out of the store as a snapshot: the snapshot
// handler encodes it for `placegraph export`.
#ifndef PLACEGRAPH_SERVICE_DAEMON_MAP_SNAPSHOT_READER_H_
#define PLACEGRAPH_SERVICE_DAEMON_MAP_SNAPSHOT_READER_H_

#include <string>

#include "service/core/status.h"
#include "service/snapshot/map_snapshot.h"
#include "storage/map_store_interface.h"

namespace placegraph::daemon {

// Every place (merged ones too), place edge, keyframe (with the place its row names), junction
// and corridor edge of `map_id` as stored now, named after `map_id` (an imported map: after the map
// its snapshot was taken of, so export -> import -> export gives the same bytes) (reads do not wait for the writer: one read may see
// a later commit than another). Errors: kNotFound for no such map, else the store's.
Result<snapshot::MapSnapshot> ReadMapSnapshot(storage::MapStoreInterface& store, const std::string& map_id);

}  // namespace placegraph::daemon

#endif  // PLACEGRAPH_SERVICE_DAEMON_MAP_SNAPSHOT_READER_H_
