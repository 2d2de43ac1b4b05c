// Co-visibility between two keyframes from the landmark ids they observe (360ST §III-B, Eq. 1-2).
// The change probability, the local consistency filter and the merges call it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_H_

#include <cstdint>
#include <span>
#include <vector>

#include "service/mapping/st360/landmark_set.h"

namespace placegraph::mapping::st360 {

// R_Co = N_common / (N_common + N_only_reference + N_only_current), 360ST Eq. 1: the
// intersection over union of two ascending, duplicate-free id lists. 0 when both are empty
// (nothing is shared, so nothing vouches for one place; ChangeProbability drops the cue then).
double CovisibilityRatio(std::span<const uint64_t> current, std::span<const uint64_t> reference);
// The same over the sets the keyframe store keeps.
double CovisibilityRatio(const LandmarkSet& current, const LandmarkSet& reference);

// R_Co as a tracker that misses nothing would see it: R_Co over the ratio two views of one spot
// share for this fleet's tracker (CovisibilityCalibration::same_spot_ratio, 1 when it misses
// nothing), at most 1. The change test, the local consistency filter and the merges all use it.
double CalibratedCovisibility(double r_co, double same_spot_ratio);

// P_Co = 1 - R_Co, 360ST Eq. 2, of a calibrated R_Co: the co-visibility cue of the change test.
double CovisibilityChangeProbability(double calibrated_r_co);

// Landmark ids as CovisibilityRatio wants them: ascending, without duplicates.
std::vector<uint64_t> NormalizedLandmarkIds(std::vector<uint64_t> ids);

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_H_
