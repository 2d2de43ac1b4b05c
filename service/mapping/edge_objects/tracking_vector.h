// The paper's tracking vector r = (r1, ..., r8) of one candidate pairing (§3.2): the robot's motion
// between two captures and the box centroid's image coordinates and displacements. The SVM
// association classifies it; the evaluation builds training sets of it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TRACKING_VECTOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TRACKING_VECTOR_H_

#include <array>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/mapping/edge_objects/track_association_interface.h"

namespace placegraph::mapping::edge_objects {

// The paper's 640x480 captures: normalised box coordinates become pixels.
inline constexpr double kImageWidthPx = 640;
inline constexpr double kImageHeightPx = 480;

using TrackingVector = std::array<float, 8>;

// §3.2: r1 distance travelled (cm), r2 angle rotated (degrees), r3/r4 the centroid x_i, y_i of the
// detection in frame i (px), r5/r6 its displacement to the candidate in frame i+1 (px), r7/r8 the
// displacement d that led to frame i ((0, 0) for a track's first detection).
TrackingVector MakeTrackingVector(const KeyframeMotion& motion, const core::Detection& before,
                                  const core::Detection& after, const Eigen::Vector2d& previous_displacement_px);

// The box centroid's displacement from `before` to `after`, in pixels.
Eigen::Vector2d CentroidDisplacementPx(const core::Detection& before, const core::Detection& after);

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TRACKING_VECTOR_H_
