// Constructed laser scans for the segmenter tests: 180° scans ray-cast against wall segments.
// Only tests include it (the mapping worker's too, for a walk through a door).
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_TEST_SCANS_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_TEST_SCANS_H_

#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"

namespace placegraph::mapping::st360::testing {

struct Wall {
  Eigen::Vector2d a, b;
};

// A wall across x = `x` from y = -half_length to half_length, with a gap of `gap` m centred on y = 0.
inline std::vector<Wall> WallWithDoor(double x, double gap, double half_length = 5.0) {
  return {{{x, -half_length}, {x, -gap / 2}}, {{x, gap / 2}, {x, half_length}}};
}

// Two walls along the x axis at y = ±width/2 from x0 to x1: a corridor.
inline std::vector<Wall> Corridor(double x0, double x1, double width) {
  return {{{x0, -width / 2}, {x1, -width / 2}}, {{x0, width / 2}, {x1, width / 2}}};
}

// A 181-beam scan over ±90° from (x, y) heading `yaw`, taken at keyframe `keyframe_id`.
inline core::Scan RaycastScan(const std::string& robot, uint64_t keyframe_id, double x, double y, double yaw,
                              const std::vector<Wall>& walls, float range_max = 12.f) {
  core::Scan scan;
  scan.map_id = "test";
  scan.robot_id = robot;
  scan.scan_id = keyframe_id;
  scan.keyframe_id = keyframe_id;
  scan.pose = core::Pose::Planar(x, y, yaw);
  scan.angle_min_rad = static_cast<float>(-std::numbers::pi / 2);
  scan.angle_increment_rad = static_cast<float>(std::numbers::pi / 180);
  scan.range_max_m = range_max;
  const Eigen::Vector2d origin(x, y);
  for (int i = 0; i <= 180; ++i) {
    const double angle = yaw + scan.angle_min_rad + i * scan.angle_increment_rad;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    double nearest = range_max;
    for (const Wall& w : walls) {
      const Eigen::Vector2d e = w.b - w.a;
      const double denom = dir.x() * e.y() - dir.y() * e.x();
      if (std::abs(denom) < 1e-12) continue;
      const Eigen::Vector2d d = w.a - origin;
      const double t = (d.x() * e.y() - d.y() * e.x()) / denom;   // along the beam
      const double u = (d.x() * dir.y() - d.y() * dir.x()) / denom;  // along the wall
      if (t > 0.0 && u >= 0.0 && u <= 1.0) nearest = std::min(nearest, t);
    }
    scan.ranges_m.push_back(static_cast<float>(nearest));
    scan.qualities.push_back(100.f);
  }
  return scan;
}

}  // namespace placegraph::mapping::st360::testing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_TEST_SCANS_H_
