#include "service/mapping/localization/observed_path.h"

namespace placegraph::mapping::localization {

ObservedPath MakeObservedPath(const core::LocalizeRequest& request) {
  ObservedPath path;
  path.first_node_detected = request.first_node_detected;
  core::JunctionType previous = request.first_node_detected ? request.first_junction : core::JunctionType::kNone;
  for (size_t k = 0; k < request.steps.size(); ++k) {
    const core::ObservedStep& step = request.steps[k];
    ObservedSegment s;
    s.start_type = previous;
    s.end_type = step.junction;
    s.kind = previous == core::JunctionType::kNone      ? SegmentKind::kFirstPartial
             : step.junction == core::JunctionType::kNone ? SegmentKind::kLastPartial
                                                          : SegmentKind::kFull;
    s.travelled_m = step.travelled_m;
    s.turn_at_end_rad = step.turn_rad;
    for (const core::ObservedObject& o : step.objects) s.objects.push_back({o.class_id, o.d_n_m});
    SortForCorrespondence(s.objects);
    path.segments.push_back(std::move(s));
    previous = step.junction;
  }
  return path;
}

}  // namespace placegraph::mapping::localization
