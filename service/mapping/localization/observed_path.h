// A localize request's observed path in the terms the evaluation function uses: one segment per
// travelled step with the detected node types at its two ends and its objects sorted for
// correspondence. Made once per request; the search and the enumerator read it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBSERVED_PATH_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBSERVED_PATH_H_

#include <vector>

#include "service/core/queries.h"
#include "service/mapping/localization/object_correspondence.h"

namespace placegraph::mapping::localization {

enum class SegmentKind {
  kFirstPartial,  // Eq. 1: began inside edge α_0 -> α_1, ends at α_1 (the first node, not detected)
  kFull,          // from a detected node to the next detected node
  kLastPartial,   // from a detected node; the robot is still inside this edge
};

struct ObservedSegment {
  SegmentKind kind = SegmentKind::kFull;
  core::JunctionType start_type = core::JunctionType::kNone;  // Td at its start; kNone: not a node
  core::JunctionType end_type = core::JunctionType::kNone;    // Td at its end; kNone: not reached
  double travelled_m = 0;
  double turn_at_end_rad = 0;  // into the next segment
  std::vector<PlacedObject> objects;  // d_n from where the segment began, sorted for correspondence
};

struct ObservedPath {
  bool first_node_detected = false;  // Eq. 3 when true, Eq. 1 when false
  std::vector<ObservedSegment> segments;
  bool ends_inside_edge() const { return segments.back().end_type == core::JunctionType::kNone; }
};

// The request as segments. The request must have passed ValidateLocalizeRequest.
ObservedPath MakeObservedPath(const core::LocalizeRequest& request);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_OBSERVED_PATH_H_
