#include "service/mapping/edge_objects/tracking_vector.h"

#include <cmath>

namespace placegraph::mapping::edge_objects {

Eigen::Vector2d CentroidDisplacementPx(const core::Detection& before, const core::Detection& after) {
  return {(after.bbox_cx - before.bbox_cx) * kImageWidthPx, (after.bbox_cy - before.bbox_cy) * kImageHeightPx};
}

TrackingVector MakeTrackingVector(const KeyframeMotion& motion, const core::Detection& before,
                                  const core::Detection& after, const Eigen::Vector2d& previous_displacement_px) {
  const Eigen::Vector2d step = CentroidDisplacementPx(before, after);
  return {static_cast<float>(100 * motion.distance_m),
          static_cast<float>(motion.rotation_rad * 180 / M_PI),
          static_cast<float>(before.bbox_cx * kImageWidthPx),
          static_cast<float>(before.bbox_cy * kImageHeightPx),
          static_cast<float>(step.x()),
          static_cast<float>(step.y()),
          static_cast<float>(previous_displacement_px.x()),
          static_cast<float>(previous_displacement_px.y())};
}

}  // namespace placegraph::mapping::edge_objects
