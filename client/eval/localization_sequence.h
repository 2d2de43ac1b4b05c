// What a robot reports after a corridor walk, as a localize request: node types from the junction
// classifier on simulated scans, lengths and turns from its SLAM poses, objects per segment with
// the detector's misses, false positives and placement noise (the edge-object tracker's). placegraph-eval localize calls it.
#ifndef PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_SEQUENCE_H_
#define PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_SEQUENCE_H_

#include <cstddef>
#include <vector>

#include "client/eval/corridor_walk.h"
#include "client/eval/segment_objects.h"
#include "client/eval/true_corridor_graph.h"
#include "client/sim/rng.h"
#include "client/sim/room_semantics.h"
#include "client/sim/simulation_options.h"
#include "client/sim/world.h"
#include "service/core/queries.h"
#include "service/core/status.h"
#include "service/mapping/junctions/junction_classifier_interface.h"

namespace placegraph::eval {

struct SequenceObservationOptions {
  double object_miss_probability = 0.3;  // an object placed along a segment is not reported at all (issue 20)
  double false_positive_rate = 0.1;      // spurious objects per placed object (issue 20)
  double spurious_d_e_m = 2.0;           // a spurious object's d_e is uniform in ±this; its d_n along the segment
  double node_scan_window_m = 1.0;       // scans arriving this close to a node vote for its type (NONE votes do not count)
  bool true_node_types = false;          // ablation: report each node's true type instead of the classifier's

  // Names the broken rule: probabilities in [0, 1], rate >= 0, window >= 0, d_e > 0.
  Status Validate() const;
};

// The robot's sensors in the world it drives. Pointers must outlive the calls.
struct SequenceSensors {
  const sim::World* world = nullptr;
  const std::vector<sim::PlacedObject>* objects = nullptr;  // the world's objects, as the fleet's run placed them
  const mapping::junctions::JunctionClassifierInterface* classifier = nullptr;
  sim::SimulationOptions simulation;    // its slam, scans and detections (the profile's) are used
  SegmentObjectEstimator place_objects = [](const std::vector<SegmentFrame>& f) { return TrackedSegmentObjects(f); };
};

// How far the report is from the truth of the walk (for finding what limits localization).
struct SequenceDiagnostics {
  size_t nodes = 0;            // node types reported (the start's too when it is a node)
  size_t nodes_mistyped = 0;   // ... that differ from the true junction's type (NONE included)
  size_t nodes_untyped = 0;    // ... where every scan said NONE (no node to the robot: see ObserveWalk)
  size_t nodes_passed_undetected = 0;  // untyped nodes between two segments, which the report joins
  size_t objects_placed = 0;   // objects the estimator placed, before misses
  size_t objects_reported = 0; // true objects reported
  size_t objects_spurious = 0; // spurious objects added
  std::vector<double> d_n_errors_m;      // |d_n - true d_n| of each reported true object
  std::vector<double> length_errors_m;   // |travelled - true| per segment
  std::vector<double> turn_errors_rad;   // |turn - true turn| per node turned at
};

struct ObservedSequence {
  core::LocalizeRequest request;  // map_id, robot_id and max_hypotheses left for the caller
  CorridorWalk walk;
  SequenceDiagnostics diagnostics;
};

// Drives `walk` with the sensors. d_n and d_e of a segment are in its own frame: from the SLAM
// pose where it began, along the line to the SLAM pose at its end node, left positive. Each
// segment's step names the type detected at its end node and the turn there into the next
// segment: the change between the lines joining each segment's SLAM end positions, as the
// localizer reads a map's turns from its junction positions (0 at the last node); first_node_detected is !walk.starts_inside, and the start node's
// type is read as the robot came to it: along the first edge, facing the node (a front scanner
// facing out of a dead end sees no END). A node where every scan says NONE is no node to the
// robot: a start there becomes a start inside the edge, a node passed joins its two segments (the
// localizer then cannot find the true path, which still holds it), the last one leaves the robot
// inside its edge (kNone). INVALID_ARGUMENT for
// bad options or a sensor missing.
Result<ObservedSequence> ObserveWalk(const CorridorWalk& walk, const TrueCorridorGraph& graph,
                                     const SequenceSensors& sensors, const SequenceObservationOptions& options,
                                     sim::Rng& rng);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_SEQUENCE_H_
