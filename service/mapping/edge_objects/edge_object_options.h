// The edge-object estimator's options (topological-localization-edge-weights §3.2, Fig. 4): how
// bearings become positions, how detections are tracked, placed on an edge, refined and faded.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_OPTIONS_H_

#include "service/core/status.h"

namespace placegraph::mapping::edge_objects {

// Which rule pairs a keyframe's detections with the tracks of the keyframe before
// (placegraph-eval edge-objects measures both; README "Edge objects" gives the figures).
enum class AssociationMethod {
  kGatedBearing,  // ours: the bearing a track's triangulated position predicts, gated
  kSvm,           // §3.2: the tracking vector r1..r8 classified by a trained SVM (the default: it links more)
};

struct EdgeObjectOptions {
  double alpha_deg = 90;             // α, camera aperture, Fig. 4
  bool bearing_from_image = false;   // β from bbox_cx with α (pin-hole) instead of the detection's bearing_rad
  AssociationMethod association = AssociationMethod::kSvm;  // kSvm needs its model file; without one, gated
  double min_confidence = 0.3;       // weaker detections are not tracked

  // Tracking (§3.2).
  int max_gap_keyframes = 2;         // a track not re-detected over this many keyframes ends
  double max_turn_deg = 10;          // r2: §3.2 tracks only across motions turning less than this
  double gate_bearing_deg = 6;       // gated: |measured - predicted bearing| accepted
  double first_gate_bearing_deg = 25;  // gated, a track of one detection: |bearing change| accepted
  int min_detections = 3;            // a track of fewer detections is no object (a false positive)

  // Triangulation (Fig. 4).
  double min_ray_angle_deg = 3;      // rays closer to parallel than this give no position
  double max_range_m = 8;            // a position farther than this from the cameras is refused

  // Placement on an edge and refinement over passes.
  double max_lateral_m = 4;          // |d_e| beyond this: not an object of that corridor
  double edge_margin_m = 1;          // a track belongs to an edge its robot was within this of
  double merge_radius_m = 1.0;       // a pass's object this close to a stored one of its class is that one
  int max_missed_passes = 3;         // fades after more passes along its edge than this without it

  // Names the broken rule: alpha_deg in (0, 180), min_confidence in [0, 1], max_gap_keyframes >= 1,
  // angles and distances > 0, min_detections >= 2, max_missed_passes >= 1.
  Status Validate() const;
};

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_OPTIONS_H_
