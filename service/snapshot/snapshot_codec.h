// The map snapshot file format (snapshot.proto) read and written: `placegraph export --format
// snapshot` and the daemon's snapshot and import handlers call it. protobuf stays behind it.
#ifndef PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_CODEC_H_
#define PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_CODEC_H_

#include <string>
#include <string_view>

#include "service/core/status.h"
#include "service/snapshot/map_snapshot.h"

namespace placegraph::snapshot {

inline constexpr uint32_t kSnapshotFormatVersion = 1;

// The snapshot's bytes, its lists sorted first (SortSnapshot) and serialized deterministically:
// one map state always gives the same bytes.
std::string EncodeSnapshot(MapSnapshot snapshot);

// The snapshot `bytes` hold. kInvalidArgument, naming what is wrong, when they are no snapshot,
// a version this build does not know, or an inconsistent one: an id twice, an enum or class id
// out of range, an edge naming a place or junction it lacks, a keyframe or junction naming no
// place it has.
Result<MapSnapshot> DecodeSnapshot(std::string_view bytes);

}  // namespace placegraph::snapshot

#endif  // PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_CODEC_H_
