// The occupancy grid a replayed log's scans draw at their corrected poses, so `placegraph render`
// can show a real log's corridors under its junctions. placegraph-replay-carmen --map-out writes it.
#ifndef PLACEGRAPH_CLIENT_REPLAY_SCAN_OCCUPANCY_H_
#define PLACEGRAPH_CLIENT_REPLAY_SCAN_OCCUPANCY_H_

#include <vector>

#include "client/sim/occupancy_grid.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::replay {

struct ScanOccupancyOptions {
  double resolution_m = 0.05;     // metres per cell
  double max_ray_m = 12.0;        // beams are traced this far at most (longer ones mark no wall)
  bool trace_no_return = false;   // beams with no return clear max_ray_m (off: windows spray rays)
  double margin_m = 1.0;          // free border around everything the scans reached
  double occupied_ratio = 0.3;    // a cell is a wall once hits / (hits + pass-throughs) reaches this

  // Names the broken rule: resolution, ray and margin > 0, ratio in (0, 1].
  Status Validate() const;
};

// Traces every beam of `scans` from its scan pose: cells it passes are seen free, the cell it ends
// in is hit (unless it ended at max_ray_m; a beam with no return is skipped unless traced). Cells never reached are unknown. The grid spans every
// traced cell plus the margin. INVALID_ARGUMENT: options invalid or no scans.
Result<sim::OccupancyGrid> OccupancyFromScans(const std::vector<const core::Scan*>& scans,
                                              const ScanOccupancyOptions& options);

}  // namespace placegraph::replay

#endif  // PLACEGRAPH_CLIENT_REPLAY_SCAN_OCCUPANCY_H_
