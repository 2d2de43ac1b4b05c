// A rigid pose in a map's common metric frame, as robots publish it.
// Used by keyframes, scans and loop closures; algorithms read position and yaw.
#ifndef PLACEGRAPH_SERVICE_CORE_POSE_H_
#define PLACEGRAPH_SERVICE_CORE_POSE_H_

#include <Eigen/Geometry>

namespace placegraph::core {

struct Pose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();              // metres
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();       // not normalised by the wire

  // A pose on the ground plane at (x, y) heading yaw (radians).
  static Pose Planar(double x, double y, double yaw);
  double yaw() const;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_POSE_H_
