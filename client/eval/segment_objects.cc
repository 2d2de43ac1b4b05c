#include "client/eval/segment_objects.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace placegraph::eval {

std::vector<PlacedSighting> InterimTriangulatedObjects(const std::vector<SegmentFrame>& frames,
                                                       double min_ray_spread_deg, double max_range_m) {
  struct Rays {
    std::vector<Eigen::Vector2d> origins, directions;
    std::map<uint16_t, int> classes;
  };
  std::map<uint32_t, Rays> by_object;
  for (const SegmentFrame& frame : frames) {
    for (size_t d = 0; d < frame.detections.size() && d < frame.true_object_ids.size(); ++d) {
      if (frame.true_object_ids[d] == 0) continue;
      Rays& rays = by_object[frame.true_object_ids[d]];
      const double angle = frame.yaw + frame.detections[d].bearing_rad;
      rays.origins.push_back(frame.position);
      rays.directions.emplace_back(std::cos(angle), std::sin(angle));
      ++rays.classes[frame.detections[d].class_id];
    }
  }
  std::vector<PlacedSighting> out;
  const double min_spread = std::sin(min_ray_spread_deg * std::numbers::pi / 180.0);
  for (const auto& [id, rays] : by_object) {
    // Least squares: the point nearest every ray's line, sum (I - d d^T) p = sum (I - d d^T) o.
    Eigen::Matrix2d a = Eigen::Matrix2d::Zero();
    Eigen::Vector2d b = Eigen::Vector2d::Zero();
    double spread = 0;
    for (size_t i = 0; i < rays.origins.size(); ++i) {
      const Eigen::Matrix2d m = Eigen::Matrix2d::Identity() - rays.directions[i] * rays.directions[i].transpose();
      a += m;
      b += m * rays.origins[i];
      const Eigen::Vector2d& d0 = rays.directions.front();
      spread = std::max(spread, std::abs(d0.x() * rays.directions[i].y() - d0.y() * rays.directions[i].x()));
    }
    if (spread < min_spread) continue;
    const Eigen::Vector2d p = a.ldlt().solve(b);
    // A point behind the first ray or far off is an ill-conditioned intersection, not an object.
    if ((p - rays.origins.front()).dot(rays.directions.front()) <= 0) continue;
    if ((p - rays.origins.front()).norm() > max_range_m) continue;
    const auto best = std::max_element(rays.classes.begin(), rays.classes.end(),
                                       [](const auto& x, const auto& y) { return x.second < y.second; });
    out.push_back({best->first, p, id});
  }
  return out;
}

}  // namespace placegraph::eval
