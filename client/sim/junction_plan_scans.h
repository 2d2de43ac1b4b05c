// Labelled junction scans on a floor plan (a loaded World, its corridors the rooms its
// semantics call corridors): as robots meet them, mostly NONE (placegraph-eval junctions), or
// balanced over the classes (placegraph-train-junctions on the tuning plans).
#ifndef PLACEGRAPH_CLIENT_SIM_JUNCTION_PLAN_SCANS_H_
#define PLACEGRAPH_CLIENT_SIM_JUNCTION_PLAN_SCANS_H_

#include <cstdint>
#include <vector>

#include "client/sim/junction_scan_set.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::sim {

// The labels of the rooms MakeWorldSemantics(world, {}, seed) calls corridors.
std::vector<uint32_t> PlanCorridorLabels(const World& world, uint64_t seed);

struct PlanScanDraw {
  uint64_t seed = 1;         // poses, noise and clutter
  int scans = 3000;          // as robots meet them: this many, from poses near uniformly drawn corridor cells
  bool balanced = false;     // true: up to none_share x scans NONE and an equal share of each other class
  double none_share = 0.2;   // balanced: the NONE share (0.2: all five alike)
  int building = 0;          // LabelledScan::building of every scan
  double lattice_m = 0.5;    // balanced: corridor cells probed this far apart to find each class's junctions
  double junction_share = 0.7;  // balanced: share of poses drawn near a probed junction of the class wanted
};

// Scans over the corridors of `world`; `options` gives poses, clutter, truth, the scanners to
// cycle through (its building options are unused). InvalidArgument when no room is a corridor
// or the options do not validate. A balanced draw can end short for classes the plan lacks.
Result<std::vector<LabelledScan>> DrawPlanJunctionScans(const World& world, const std::vector<uint32_t>& corridors,
                                                        const JunctionScanSetOptions& options,
                                                        const PlanScanDraw& draw);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_JUNCTION_PLAN_SCANS_H_
