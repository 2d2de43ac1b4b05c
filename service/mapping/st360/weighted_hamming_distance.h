// The semantic difference of two keyframes from their object class counts (360ST §III-C 2).
// The change probability calls it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_WEIGHTED_HAMMING_DISTANCE_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_WEIGHTED_HAMMING_DISTANCE_H_

#include "service/mapping/st360/class_counts.h"

namespace placegraph::mapping::st360 {

// P_Ob = sum_c w_c I_c (360ST Eq. 3) with w_c = (N_cur^c + N_ref^c) / (sum N_cur + sum N_ref)
// (Eq. 4) and I_c = 0 when (N_ref^c - th)(N_cur^c - th) > 0, else 1 (Eq. 5): the share of all
// detected objects whose class is present in one frame only. In [0, 1]; 1 when exactly one frame
// has objects; 0 when neither has any (Eq. 4 is 0/0 there; ChangeProbability drops the cue then).
double WeightedHammingDistance(const ClassCounts& current, const ClassCounts& reference, double th);

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_WEIGHTED_HAMMING_DISTANCE_H_
