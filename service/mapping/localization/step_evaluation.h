// One observed segment against one directed edge of the map: the gates (length, turn) and the
// segment's factor of W. The path search and the enumerator both score paths with these.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_STEP_EVALUATION_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_STEP_EVALUATION_H_

#include <cstdint>
#include <span>

#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/observed_path.h"
#include "service/mapping/localization/path_localizer_options.h"

namespace placegraph::mapping::localization {

// Whether `segment` can have been travelled along an edge of `length_m`: |d_α| within the length
// gate for a full edge; not longer than the edge plus the gate when travelled in part.
bool LengthFits(const ObservedSegment& segment, double length_m, const PathLocalizerOptions& options);

// Whether the map's turn from `in` into `out` (they meet at in's end) is within the turn gate of
// the measured one (§3.3, ±10°).
bool TurnFits(const LocalizationMap& map, uint32_t in, uint32_t out, double measured_turn_rad,
              const PathLocalizerOptions& options);

struct StepWeight {
  double type_factor = 0;     // f_0 (first partial segment) or f_j
  double d_alpha_m = 0;       // node-distance difference (0 for a first partial segment)
  double object_product = 0;  // Π f_i e^{-γ1 d_o} over the segment's objects
  double weight = 0;          // f_0 + objects, or EdgeWeight: in [0, 2]
};

// The segment's factor of W on directed edge `e`. d_α: |edge length - travelled| on a full edge;
// on the edge the robot is still inside, how far it travelled past the edge's end (0 inside).
// Objects: a full edge's every visible object; a first partial segment's those in the part
// travelled (d_n >= length - travelled, compared from the estimated start); a last partial
// segment's those up to view_ahead_m past the robot.
StepWeight EvaluateStep(const LocalizationMap& map, const ObservedSegment& segment, uint32_t e,
                        const PathLocalizerOptions& options);

// An upper bound of EvaluateStep(...).weight without the correspondence: the objects one side has
// more of than the other (per class) go without a pair, every d_o is taken as 0.
double StepWeightBound(const LocalizationMap& map, const ObservedSegment& segment, uint32_t e,
                       const PathLocalizerOptions& options);

// W (Eq. 1 or 3) from the step weights of a path's segments, in order.
double PathWeight(const ObservedPath& path, std::span<const StepWeight> steps);

// W (Eq. 1 or 3) of a path whose every step fits: edges[k] travelled as path.segments[k].
double ScorePath(const LocalizationMap& map, const ObservedPath& path, std::span<const uint32_t> edges,
                 const PathLocalizerOptions& options);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_STEP_EVALUATION_H_
