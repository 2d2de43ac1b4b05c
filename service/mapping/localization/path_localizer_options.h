// Every parameter of the path localizer (topological-localization-edge-weights §3.3), named after
// the paper's symbols where it has one. The daemon's localize handler and placegraph-eval fill it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_LOCALIZER_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_LOCALIZER_OPTIONS_H_

#include <cstdint>

#include "service/core/status.h"

namespace placegraph::mapping::localization {

struct PathLocalizerOptions {
  double gamma1 = 0.005;  // γ1, Eq. 1 and 3: weight of the objects' distance differences d_o (1/m)
  double gamma2 = 0.1;    // γ2, Eq. 1 and 3: weight of the node-distance differences d_α (1/m)
  double f_i = 0.8;       // f_i, Eq. 5: factor per object without correspondence, in (0, 1]
  // §3.3: a pair of consecutive edges is evaluated only if the map's turn at their common node is
  // within this of the measured turn (rad, 10 degrees).
  double turn_gate_rad = 0.17453292519943295;
  // Length gate (ours; the paper gates turns only): a travelled segment fits an edge when
  // |d_α| <= length_gate_m + length_gate_fraction * edge length. Beyond it e^{-γ2 d_α} is small
  // anyway, and the gate is what keeps the search from growing every edge of the map.
  double length_gate_m = 2.0;
  double length_gate_fraction = 0.2;
  // Object correspondence gate (ours): an annotated and a detected object farther apart than this
  // along the edge are never paired (m). Table 2 pairs a door 12.70 m off, so the default passes it.
  double object_gate_m = 15.0;
  // Objects on the edge the robot is still inside that count as expected: those up to this far
  // ahead of the robot's position (m); farther ones it has not passed yet.
  double view_ahead_m = 0.0;
  uint32_t default_top_k = 5;   // top-k when the request asks for 0
  uint32_t max_top_k = 100;     // a request asking for more gets this many
  uint32_t max_steps = 16;      // P - 1 at most: travelled segments a request may hold

  // The paper as written: no length gate and no correspondence gate (DEPARTURES.md §2, §3).
  static PathLocalizerOptions Paper();

  // Names the broken rule: γ1, γ2 >= 0; f_i in (0, 1]; turn gate in (0, pi]; length gates >= 0;
  // object gate > 0 (gates may be infinite); view ahead >= 0; 1 <= default_top_k <= max_top_k; max_steps >= 1 (all finite).
  Status Validate() const;
};

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_LOCALIZER_OPTIONS_H_
