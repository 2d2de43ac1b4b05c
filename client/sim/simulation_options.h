// Every knob of a simulated run in one struct: the fleet's motion and every sensor and SLAM
// error model. SimulateRun and placegraph-sim's flags fill it; each part validates itself.
#ifndef PLACEGRAPH_CLIENT_SIM_SIMULATION_OPTIONS_H_
#define PLACEGRAPH_CLIENT_SIM_SIMULATION_OPTIONS_H_

#include <cstdint>

#include "client/sim/fleet_simulator.h"
#include "client/sim/junction_truth.h"
#include "client/sim/laser_scanner.h"
#include "client/sim/loop_closure_detector.h"
#include "client/sim/object_detector.h"
#include "client/sim/room_semantics.h"
#include "client/sim/slam_error_model.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct SimulationOptions {
  // Every random choice of the run (tours, objects, noise) derives from it; SimulateRun
  // overwrites fleet.tour.seed with it.
  uint64_t seed = 1;
  FleetOptions fleet;               // robots, tours, revisits, motion, keyframe spacing, landmark range
  SemanticsOptions semantics;       // room categories and the objects in them
  SlamErrorOptions slam;            // pose drift and noise, landmark dropout, descriptor bits, tracking loss
  DetectionOptions detections;      // the object detector (camera aperture, misses, false positives, delay)
  ScanOptions scans;                // the 2D laser
  LoopClosureOptions loop_closures;  // re-entries of places seen before
  JunctionTruthOptions junction_truth;  // how ground-truth junction types are read from the grid

  // The first broken rule of any part.
  Status Validate() const;
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_SIMULATION_OPTIONS_H_
