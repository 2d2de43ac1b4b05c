// The laser scan a robot of the synthetic floor takes at a keyframe: the 6 m square room it
// stands in, with a doorway in each wall it walks through. placegraph-bench-restart sends one per keyframe.
#ifndef PLACEGRAPH_BENCH_RESTART_ROOM_SCAN_H_
#define PLACEGRAPH_BENCH_RESTART_ROOM_SCAN_H_

#include "service/core/ingest_messages.h"

namespace placegraph::bench {

struct RoomScanOptions {
  double room_size_m = 6.0;   // the synthetic floor's rooms (SyntheticFloorOptions::room_size_m)
  int beams = 180;            // one full turn
  double door_width_m = 1.0;  // in the walls across the robot's row, centred on its path
  float range_max_m = 15.f;   // beyond the far wall of the room past a doorway
};

// A scan at `keyframe`'s pose, scan_id = keyframe_id, as robots send them: beams start behind the
// robot and turn once; a beam through a doorway ends at the next room's walls.
core::Scan RoomScanAt(const core::Keyframe& keyframe, const RoomScanOptions& options);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_RESTART_ROOM_SCAN_H_
