// The place change test between a keyframe and a reference keyframe (360ST §III-D, Eq. 6), with
// the ablation switches and the rule for frames without detections. The segmenter calls it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_CHANGE_PROBABILITY_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_CHANGE_PROBABILITY_H_

#include <cstdint>
#include <optional>
#include <span>

#include "service/mapping/st360/class_counts.h"
#include "service/mapping/st360/landmark_set.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

// What the change test reads of one keyframe.
struct SceneView {
  const LandmarkSet& landmarks;
  const ClassCounts& objects;           // empty when it has no detections (none sent, or none seen)
};

struct ChangeEvidence {
  std::optional<double> p_co;  // P_Co = 1 - R_Co (Eq. 2); absent when the cue is off or unobserved
  std::optional<double> p_ob;  // P_Ob (Eq. 3); absent when the cue is off or unobserved
  double p_change = 0.0;       // Eq. 6 over the cues present
  bool changed = false;        // p_change > change_threshold: a new scene
};

// P_change = (P_Co + P_Ob) / 2 (360ST Eq. 6). A cue is left out when it is switched off or when
// neither frame observed anything for it (no landmarks in either; no detections in either: Eq. 4
// is 0/0 and an empty room says nothing about which room it is), and P_change is then the one
// cue left; with no cue left it is 0 (no evidence of a change). A frame with detections against
// one without keeps the formula's value, P_Ob = 1. R_Co is divided by `same_spot_ratio` (at most
// 1 after; see CovisibilityCalibration) before P_Co = 1 - R_Co.
ChangeEvidence ChangeProbability(const ChangeOptions& options, const SceneView& current, const SceneView& reference,
                                 double same_spot_ratio = 1.0);

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_CHANGE_PROBABILITY_H_
