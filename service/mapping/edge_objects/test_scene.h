// A straight corridor for the edge-object tests: a robot driving along x in 0.5 m keyframes past
// objects, seeing each inside a 90° aperture within 6 m at its exact bearing.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TEST_SCENE_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TEST_SCENE_H_

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"

namespace placegraph::mapping::edge_objects::testing {

struct SceneObject {
  uint16_t class_id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

// What a camera at `position` heading `yaw` reports of `objects`, in their order.
inline std::vector<core::Detection> SeenFrom(const Eigen::Vector2d& position, double yaw,
                                             const std::vector<SceneObject>& objects) {
  std::vector<core::Detection> out;
  for (const SceneObject& o : objects) {
    const Eigen::Vector2d d = o.position - position;
    const double bearing = std::remainder(std::atan2(d.y(), d.x()) - yaw, 2 * M_PI);
    if (d.norm() > 6 || std::abs(bearing) > M_PI / 4) continue;
    core::Detection det;
    det.class_id = o.class_id;
    det.confidence = 0.9f;
    det.bearing_rad = static_cast<float>(bearing);
    det.bbox_cx = static_cast<float>(0.5 - bearing / (M_PI / 2));
    det.bbox_cy = static_cast<float>(0.5 + std::atan2(0.5, d.norm()) / (M_PI / 3));
    out.push_back(det);
  }
  return out;
}

inline core::Keyframe KeyframeAt(const std::string& robot, uint64_t id, const Eigen::Vector2d& position, double yaw) {
  core::Keyframe k;
  k.map_id = "lab";
  k.robot_id = robot;
  k.keyframe_id = id;
  k.pose = core::Pose::Planar(position.x(), position.y(), yaw);
  return k;
}

}  // namespace placegraph::mapping::edge_objects::testing

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TEST_SCENE_H_
