// W of topological-localization-edge-weights Eq. 3: the weight of a path α_1..α_P when the robot
// started at α_1 and detected it (Eq. 1 with its first factor equal to 2).
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_WEIGHT_DETECTED_FIRST_NODE_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_WEIGHT_DETECTED_FIRST_NODE_H_

#include <span>

namespace placegraph::mapping::localization {

// Eq. 3: W = 1/2^{P-1} Π_{j=1}^{P-1} edge_weights[j-1], the EdgeWeight of each of the P - 1
// edges travelled. In [0, 1].
double PathWeightDetectedFirstNode(std::span<const double> edge_weights);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_WEIGHT_DETECTED_FIRST_NODE_H_
