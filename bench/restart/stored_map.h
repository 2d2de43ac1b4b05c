// A map file made the way placegraphd makes it: synthetic keyframes and their scans through the
// real ingest pipeline into the real SQLite store, mapped by the real mapping worker.
// placegraph-bench-restart builds one per size, then restarts on it.
#ifndef PLACEGRAPH_BENCH_RESTART_STORED_MAP_H_
#define PLACEGRAPH_BENCH_RESTART_STORED_MAP_H_

#include <cstdint>
#include <string>

#include "bench/mapping/synthetic_floor.h"
#include "bench/restart/room_scan.h"
#include "service/core/status.h"

namespace placegraph::bench {

struct StoredMapOptions {
  uint64_t keyframes = 20000;        // published, each followed by its scan
  SyntheticFloorOptions floor;       // where the robots walk (map id, robots, rows)
  RoomScanOptions scan;              // what their lasers see
  uint64_t settle_every = 2000;      // keyframes between waits for the store and the worker,
                                     // which bound both queues as acks bound a robot's history
  // Names the broken rule: keyframes and settle_every > 0, the scan's room the floor's.
  Status Validate() const;
};

struct StoredMapFigures {
  uint64_t keyframes = 0;  // stored
  double seconds = 0;      // to publish, store and map them
};

// Creates `path` (which must not exist) holding map options.floor.map_id; returns once the store
// is closed. Errors: the store's, or a sample the pipeline refused.
Result<StoredMapFigures> BuildStoredMap(const std::string& path, const StoredMapOptions& options);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_RESTART_STORED_MAP_H_
