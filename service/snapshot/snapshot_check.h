// Whether a decoded map snapshot is one map: DecodeSnapshot calls it before anything is imported,
// so a damaged or hand-made file changes nothing stored.
#ifndef PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_CHECK_H_
#define PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_CHECK_H_

#include "service/core/status.h"
#include "service/snapshot/map_snapshot.h"

namespace placegraph::snapshot {

// kInvalidArgument naming the first broken rule: ids are non-zero and unique (places, place
// edges, keyframes per robot, junctions, corridor edges), and in their layer's range of the map's
// edge table (core/junction_graph.h: place edges and junctions below 2^48, corridor edges
// 2^48 + a layer id), so no import overwrites one edge with another; a place edge joins two places it has,
// a corridor edge two junctions, a place is merged into one it has; a keyframe's and a junction's
// place (when not 0) is one it has.
Status CheckSnapshot(const MapSnapshot& snapshot);

}  // namespace placegraph::snapshot

#endif  // PLACEGRAPH_SERVICE_SNAPSHOT_SNAPSHOT_CHECK_H_
