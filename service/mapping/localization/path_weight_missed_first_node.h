// W of topological-localization-edge-weights Eq. 1: the weight of a path α_1..α_P when the robot
// started inside the edge α_0 -> α_1 and its first node was not detected.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_WEIGHT_MISSED_FIRST_NODE_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_WEIGHT_MISSED_FIRST_NODE_H_

#include <span>

namespace placegraph::mapping::localization {

// Eq. 1: W = 1/2^P (f_0 + Π_{N1..N2} f_i e^{-γ1 d_o}) · Π_{j=1}^{P-1} edge_weights[j-1], with
// f_0 = NodeTypeFactor of α_1, first_object_product the objects of the part of α_0 -> α_1
// travelled (ObjectProduct), and edge_weights the EdgeWeight of each edge after it (P - 1 of
// them). In [0, 1].
double PathWeightMissedFirstNode(double f_0, double first_object_product, std::span<const double> edge_weights);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_WEIGHT_MISSED_FIRST_NODE_H_
