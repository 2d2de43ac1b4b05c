// Co-visibility between two keyframes from the landmark ids they observe (360ST §III-B).
// The change probability and the local consistency filter call it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_H_

#include <cstdint>
#include <span>
#include <vector>

namespace placegraph::mapping::st360 {

// R_Co = N_common / (N_common + N_only_reference + N_only_current), 360ST Eq. 1: the
// intersection over union of two ascending, duplicate-free id lists. 0 when both are empty
// (nothing is shared, so nothing vouches for one place; ChangeProbability drops the cue then).
double CovisibilityRatio(std::span<const uint64_t> current, std::span<const uint64_t> reference);

// Landmark ids as CovisibilityRatio wants them: ascending, without duplicates.
std::vector<uint64_t> NormalizedLandmarkIds(std::vector<uint64_t> ids);

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_COVISIBILITY_H_
