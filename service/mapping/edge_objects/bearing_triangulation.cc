#include "service/mapping/edge_objects/bearing_triangulation.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace placegraph::mapping::edge_objects {
namespace {

Eigen::Vector2d Direction(const CameraRay& ray) { return {std::cos(ray.direction_rad), std::sin(ray.direction_rad)}; }

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool InFront(const CameraRay& ray, const Eigen::Vector2d& point) { return Direction(ray).dot(point - ray.origin) > 0; }

}  // namespace

double BearingFromImageX(double bbox_cx, double alpha_rad) {
  return std::atan((1.0 - 2.0 * bbox_cx) * std::tan(0.5 * alpha_rad));
}

CameraRay RayOf(const Eigen::Vector2d& position, double yaw, double bearing_rad) {
  return {position, yaw + bearing_rad};
}

std::optional<Eigen::Vector2d> TriangulateBearings(const CameraRay& a, const CameraRay& b, double min_angle_rad) {
  const Eigen::Vector2d da = Direction(a), db = Direction(b);
  const double sine = Cross(da, db);
  if (std::abs(sine) < std::sin(min_angle_rad)) return std::nullopt;
  // a.origin + s da = b.origin + t db; s from the cross product with db.
  const double s = Cross(b.origin - a.origin, db) / sine;
  const Eigen::Vector2d o = a.origin + s * da;
  if (s <= 0 || !InFront(b, o)) return std::nullopt;
  return o;
}

std::optional<Eigen::Vector2d> IntersectRays(std::span<const CameraRay> rays, double min_angle_rad) {
  if (rays.size() < 2) return std::nullopt;
  double lowest = rays[0].direction_rad, highest = lowest;
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
  for (const CameraRay& ray : rays) {
    // Unwrapped against the first ray: a track spans far less than half a turn.
    const double d = std::remainder(ray.direction_rad - rays[0].direction_rad, 2 * M_PI);
    lowest = std::min(lowest, rays[0].direction_rad + d);
    highest = std::max(highest, rays[0].direction_rad + d);
    const Eigen::Vector2d u = Direction(ray);
    const Eigen::Matrix2d across = Eigen::Matrix2d::Identity() - u * u.transpose();  // distance off the ray
    normal += across;
    rhs += across * ray.origin;
  }
  if (highest - lowest < min_angle_rad) return std::nullopt;
  if (std::abs(normal.determinant()) < 1e-12) return std::nullopt;
  const Eigen::Vector2d o = normal.ldlt().solve(rhs);
  for (const CameraRay& ray : rays) {
    if (!InFront(ray, o)) return std::nullopt;
  }
  return o;
}

}  // namespace placegraph::mapping::edge_objects
