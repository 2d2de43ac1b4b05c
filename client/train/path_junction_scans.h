// Labelled scans along the tours a simulated fleet drives in a plan: the scans the junction layer
// classifies (straight motion, rooms and doors included), labelled with the plan's true type.
#ifndef PLACEGRAPH_CLIENT_TRAIN_PATH_JUNCTION_SCANS_H_
#define PLACEGRAPH_CLIENT_TRAIN_PATH_JUNCTION_SCANS_H_

#include <cstdint>
#include <vector>

#include "client/sim/junction_scan_set.h"
#include "client/sim/world.h"
#include "service/core/status.h"
#include "service/mapping/junction_layer/straight_motion_gate.h"

namespace placegraph::train {

struct PathScanDraw {
  uint64_t seed = 1000;          // the tours' starts and order, heading noise, clutter
  int building = 0;              // LabelledScan::building of every scan
  int robots = 3;                // tours planned as for a fleet of this many
  double spacing_m = 0.25;       // a pose every this along each tour
  double heading_noise_deg = 3.0;  // std dev of the heading about the path's direction
  int junction_scans = 400;      // at most this many scans typed END, T, L or CROSS, evenly along the tours
  int none_scans = 600;          // at most this many NONE scans (rooms, doors, straight corridor), evenly too
  mapping::junction_layer::StraightMotionGateOptions gate;  // the layer's gate: only scans it classifies

  // Names the broken rule: robots >= 1, spacing > 0, noise >= 0, scan counts >= 0, gate valid.
  Status Validate() const;
};

// Plans the fleet's tours (sim::PlanTours), walks them, keeps the poses the straight-motion gate
// lets through whose truth JunctionPoseSampler::TruthAt knows (a robot leaving a junction or crossing
// a corridor has none), and scans an even pick of them with `options`' scanners in turn.
// Errors: the options', the tour planner's.
Result<std::vector<sim::LabelledScan>> DrawPathJunctionScans(const sim::World& world,
                                                             const std::vector<uint32_t>& corridors,
                                                             const sim::JunctionScanSetOptions& options,
                                                             const PathScanDraw& draw);

}  // namespace placegraph::train

#endif  // PLACEGRAPH_CLIENT_TRAIN_PATH_JUNCTION_SCANS_H_
