// One travelled edge's factor in the evaluation function W of topological-localization-edge-weights
// (Eq. 1 and 3): f_j e^{-γ2 d_α} + Π_i f_i e^{-γ1 d_o_i}. The path weights multiply them.
//
// d_α (Table 2's "d_n j=1 = 0.21"): |length of the map edge - distance the robot travelled between
// the two detected nodes|. d_o: |annotated d_n - detected d_n| of a corresponding pair (Table 2's
// 12.70 = |3 - 15.70| for the door of Table 1); objects without correspondence add d_o = 0 and a
// factor f_i (ObjectClassFactor).
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_WEIGHT_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_WEIGHT_H_

#include "service/mapping/localization/object_correspondence.h"

namespace placegraph::mapping::localization {

// Π_i f_i e^{-γ1 d_o_i} over one edge's objects: f_i^N_C e^{-γ1 Σ d_o}. In (0, 1].
double ObjectProduct(const ObjectCorrespondence& correspondence, double gamma1, double f_i);

// f_j e^{-γ2 d_α} + object_product (Eq. 1 and 3, one factor of the product over j). In [0, 2].
double EdgeWeight(double f_j, double d_alpha_m, double object_product, double gamma2);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_WEIGHT_H_
