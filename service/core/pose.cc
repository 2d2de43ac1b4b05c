#include "service/core/pose.h"

#include <cmath>

namespace placegraph::core {

Pose Pose::Planar(double x, double y, double yaw) {
  Pose p;
  p.translation = Eigen::Vector3d(x, y, 0.0);
  p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return p;
}

double Pose::yaw() const {
  const Eigen::Quaterniond& q = rotation;
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                    1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

}  // namespace placegraph::core
