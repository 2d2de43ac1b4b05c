// How routes are found and described: pose snapping, the nominal speed of `--cost time`, turn
// thresholds of the directions. The daemon's route handler holds one.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_OPTIONS_H_

#include "service/core/status.h"

namespace placegraph::mapping::routing {

struct RouteOptions {
  // A pose this close to a junction snaps to it, before any place (m).
  double junction_snap_radius_m = 1.5;
  // A pose in no place's extent snaps to the nearest node this close (m); farther: a bad pose.
  double max_snap_distance_m = 10.0;
  // Padding of a place's keyframe extent when asking whether it holds a pose (m).
  double extent_margin_m = 0.5;
  // `--cost time` on an edge no robot's traversal time is known for: its length at this speed (m/s).
  double nominal_speed_mps = 0.8;
  // Directions: a heading change under this is "go straight", over it a turn (rad, 30 degrees).
  double turn_threshold_rad = 0.5236;
  // ... and over this a U-turn (rad, 150 degrees).
  double u_turn_threshold_rad = 2.618;

  // κ (ours), `--cost localizable`: an edge W cannot tell from another costs (1 + κ) × its length,
  // one it always tells apart its length (localizable_cost.h).
  double localizability_weight = 1.0;

  // Names the broken rule: radii, margin, κ >= 0; max snap, speed > 0; 0 < turn < u-turn <= pi.
  Status Validate() const;
};

}  // namespace placegraph::mapping::routing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_OPTIONS_H_
