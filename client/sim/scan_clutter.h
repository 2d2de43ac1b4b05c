// Clutter in a simulated laser scan: people and boxes standing in free space, as discs the
// beams hit before the walls. The junction scan set adds it to training and evaluation scans.
#ifndef PLACEGRAPH_CLIENT_SIM_SCAN_CLUTTER_H_
#define PLACEGRAPH_CLIENT_SIM_SCAN_CLUTTER_H_

#include "client/sim/laser_scanner.h"
#include "client/sim/occupancy_grid.h"
#include "client/sim/rng.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct ClutterOptions {
  double probability = 0.5;    // chance a scan has any clutter
  int max_objects = 3;         // then 1..this discs
  double min_radius_m = 0.15;  // disc radius, uniform in [min, max]
  double max_radius_m = 0.35;
  double min_range_m = 0.8;    // disc centres lie this far ...
  double max_range_m = 6.0;    // ... to this far from the scanner, on a free cell

  // Names the broken rule: probability in [0, 1], max_objects >= 0, 0 < min_radius <= max_radius,
  // 0 < min_range <= max_range.
  Status Validate() const;
};

// Draws discs around the scanner at `position` (on free cells of `grid`, clear of the scanner)
// and shortens the readings of the beams (`scan` geometry, `yaw`) that hit one first; a hit
// gets the quality of a close return.
void AddClutter(const ClutterOptions& options, const OccupancyGrid& grid, const ScanOptions& scan,
                const Eigen::Vector2d& position, double yaw, LaserReadings& readings, Rng& rng);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_SCAN_CLUTTER_H_
