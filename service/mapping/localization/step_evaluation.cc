#include "service/mapping/localization/step_evaluation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "service/mapping/localization/edge_type_factor.h"
#include "service/mapping/localization/edge_weight.h"
#include "service/mapping/localization/node_type_factor.h"
#include "service/mapping/localization/object_class_factor.h"
#include "service/mapping/localization/path_weight_detected_first_node.h"
#include "service/mapping/localization/path_weight_missed_first_node.h"

namespace placegraph::mapping::localization {
namespace {

double NodeDistanceDifference(const ObservedSegment& segment, double length_m) {
  if (segment.kind == SegmentKind::kFull) return std::abs(length_m - segment.travelled_m);
  if (segment.kind == SegmentKind::kLastPartial) return std::max(0.0, segment.travelled_m - length_m);
  return 0.0;
}

double TypeFactor(const LocalizationMap& map, const ObservedSegment& segment, uint32_t e) {
  const DirectedEdge& d = map.edges()[e];
  if (segment.kind == SegmentKind::kFirstPartial) return NodeTypeFactor(segment.end_type, map.type_at(d.to));
  return EdgeTypeFactor(segment.start_type, map.type_at(d.from), segment.end_type, map.type_at(d.to));
}

// What the correspondence of `segment` on `d` compares: the window of annotated objects expected.
CorrespondenceParams CorrespondenceOn(const DirectedEdge& d, const ObservedSegment& segment,
                                      const PathLocalizerOptions& options) {
  CorrespondenceParams params;
  params.gamma1 = options.gamma1;
  params.f_i = options.f_i;
  params.gate_m = options.object_gate_m;
  if (segment.kind == SegmentKind::kFirstPartial) {
    params.annotated_shift_m = d.length_m - segment.travelled_m;  // the robot's estimated start
    params.window_lo_m = params.annotated_shift_m;
  } else if (segment.kind == SegmentKind::kLastPartial) {
    params.window_hi_m = segment.travelled_m + options.view_ahead_m;
  }
  return params;
}

}  // namespace

bool LengthFits(const ObservedSegment& segment, double length_m, const PathLocalizerOptions& options) {
  const double gate = options.length_gate_m + options.length_gate_fraction * length_m;
  if (segment.kind == SegmentKind::kFull) return std::abs(length_m - segment.travelled_m) <= gate;
  return segment.travelled_m - length_m <= gate;
}

bool TurnFits(const LocalizationMap& map, uint32_t in, uint32_t out, double measured_turn_rad,
              const PathLocalizerOptions& options) {
  const double map_turn = map.edges()[out].heading_rad - map.edges()[in].heading_rad;
  double d = measured_turn_rad - map_turn;
  // Both headings are in [-pi, pi]: one or two turns round bring a measured turn of a few pi back.
  if (std::abs(d) > 8 * std::numbers::pi) d = std::remainder(d, 2 * std::numbers::pi);
  while (d > std::numbers::pi) d -= 2 * std::numbers::pi;
  while (d < -std::numbers::pi) d += 2 * std::numbers::pi;
  return std::abs(d) <= options.turn_gate_rad;
}

StepWeight EvaluateStep(const LocalizationMap& map, const ObservedSegment& segment, uint32_t e,
                        const PathLocalizerOptions& options) {
  const DirectedEdge& d = map.edges()[e];
  StepWeight w;
  w.type_factor = TypeFactor(map, segment, e);
  w.d_alpha_m = NodeDistanceDifference(segment, d.length_m);
  const ObjectCorrespondence c =
      FindCorrespondence(map.objects(e), segment.objects, CorrespondenceOn(d, segment, options), /*with_pairs=*/false);
  w.object_product = ObjectProduct(c, options.gamma1, options.f_i);
  w.weight = segment.kind == SegmentKind::kFirstPartial
                 ? w.type_factor + w.object_product
                 : EdgeWeight(w.type_factor, w.d_alpha_m, w.object_product, options.gamma2);
  return w;
}

double StepWeightBound(const LocalizationMap& map, const ObservedSegment& segment, uint32_t e,
                       const PathLocalizerOptions& options) {
  const DirectedEdge& d = map.edges()[e];
  const double type_factor = TypeFactor(map, segment, e);
  // d_o >= 0 and at least MinimumUnmatched objects go without a pair.
  const uint32_t unmatched = MinimumUnmatched(map.objects(e), segment.objects, CorrespondenceOn(d, segment, options));
  const double objects = ObjectClassFactor(unmatched, options.f_i);
  if (segment.kind == SegmentKind::kFirstPartial) return type_factor + objects;
  return EdgeWeight(type_factor, NodeDistanceDifference(segment, d.length_m), objects, options.gamma2);
}

double PathWeight(const ObservedPath& path, std::span<const StepWeight> steps) {
  thread_local std::vector<double> edge_weights;
  edge_weights.clear();
  const bool missed = !path.first_node_detected;
  for (size_t k = missed ? 1 : 0; k < steps.size(); ++k) edge_weights.push_back(steps[k].weight);
  return missed ? PathWeightMissedFirstNode(steps[0].type_factor, steps[0].object_product, edge_weights)
                : PathWeightDetectedFirstNode(edge_weights);
}

double ScorePath(const LocalizationMap& map, const ObservedPath& path, std::span<const uint32_t> edges,
                 const PathLocalizerOptions& options) {
  thread_local std::vector<StepWeight> steps;
  steps.clear();
  for (size_t k = 0; k < edges.size(); ++k) steps.push_back(EvaluateStep(map, path.segments[k], edges[k], options));
  return PathWeight(path, steps);
}

}  // namespace placegraph::mapping::localization
