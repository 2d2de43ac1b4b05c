#include "service/mapping/st360/change_probability.h"

#include <algorithm>

#include "service/mapping/st360/covisibility.h"
#include "service/mapping/st360/weighted_hamming_distance.h"

namespace placegraph::mapping::st360 {

ChangeEvidence ChangeProbability(const ChangeOptions& options, const SceneView& current, const SceneView& reference,
                                 double same_spot_ratio) {
  ChangeEvidence evidence;
  if (options.use_covisibility && !(current.landmarks.empty() && reference.landmarks.empty())) {
    evidence.p_co = CovisibilityChangeProbability(
        CalibratedCovisibility(CovisibilityRatio(current.landmarks, reference.landmarks), same_spot_ratio));
  }
  if (options.use_objects) {
    const bool both_empty = current.objects.empty() && reference.objects.empty();
    const bool one_empty = current.objects.empty() != reference.objects.empty();
    if (both_empty) {
      if (options.both_empty == ChangeOptions::NoDetections::kZero) evidence.p_ob = 0.0;
    } else if (!one_empty || options.one_empty_is_change) {
      evidence.p_ob = WeightedHammingDistance(current.objects, reference.objects, options.th);
    }
  }
  if (evidence.p_co && evidence.p_ob) {
    const double w = options.covisibility_weight;
    evidence.p_change = w * *evidence.p_co + (1.0 - w) * *evidence.p_ob;
    if (options.object_role == ChangeOptions::ObjectRole::kVetoOnly) {
      evidence.p_change = std::min(evidence.p_change, *evidence.p_co);
    }
  } else if (evidence.p_co) {
    evidence.p_change = *evidence.p_co;
  } else if (evidence.p_ob) {
    evidence.p_change = *evidence.p_ob;
  }
  evidence.changed = evidence.p_change > options.change_threshold;
  return evidence;
}

}  // namespace placegraph::mapping::st360
