// Ground-truth junction type at a pose, from the grid's geometry: count the corridor outlets
// around it (NONE / END / T / L / CROSS as in the laser paper). SimulateRun labels keyframes with it.
#ifndef PLACEGRAPH_CLIENT_SIM_JUNCTION_TRUTH_H_
#define PLACEGRAPH_CLIENT_SIM_JUNCTION_TRUTH_H_

#include "client/sim/occupancy_grid.h"
#include "client/sim/room_labels.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct JunctionTruthOptions {
  double probe_radius_m = 2.0;     // a direction is an outlet when free corridor reaches this far
  int num_rays = 72;               // directions probed all round
  double min_outlet_deg = 15.0;    // narrower open sectors are noise, not outlets
  double straight_tolerance_deg = 45.0;  // two outlets this close to opposite make a straight corridor

  // Names the broken rule: radius > 0, rays >= 8, angles in (0, 180).
  Status Validate() const;
};

// Rays from `position` travel only through free cells of the pose's own room label (door
// lines and other rooms stop them), so a door is not an outlet. Open sectors of at least
// min_outlet_deg: 1 -> END, 2 -> NONE if about opposite else L, 3 -> T, 4+ -> CROSS; none,
// or one sector wider than 270° (open space) -> NONE.
core::JunctionType TrueJunctionAt(const OccupancyGrid& grid, const RoomLabelImage& labels, uint32_t room_label,
                                  const Eigen::Vector2d& position, const JunctionTruthOptions& options);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_JUNCTION_TRUTH_H_
