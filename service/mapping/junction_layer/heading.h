// Angles of headings on the ground plane: the signed difference of two headings, wrapped. The
// gate and the corridor edges (heading change between junctions) use it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_HEADING_H_
#define PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_HEADING_H_

#include <cmath>
#include <numbers>

namespace placegraph::mapping::junction_layer {

// to - from, in (-pi, pi]: how far a robot turned (left positive) going from heading `from` to `to`.
inline double HeadingDifference(double to, double from) {
  double d = std::remainder(to - from, 2 * std::numbers::pi);
  if (d <= -std::numbers::pi) d += 2 * std::numbers::pi;
  return d;
}

}  // namespace placegraph::mapping::junction_layer

#endif  // PLACEGRAPH_SERVICE_MAPPING_JUNCTION_LAYER_HEADING_H_
