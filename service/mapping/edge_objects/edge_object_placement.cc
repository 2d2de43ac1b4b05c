#include "service/mapping/edge_objects/edge_object_placement.h"

#include <algorithm>

namespace placegraph::mapping::edge_objects {

std::optional<EdgePlacement> PlaceOnEdge(const EdgeGeometry& edge, const Eigen::Vector2d& position) {
  const Eigen::Vector2d along = edge.to - edge.from;
  const double length = along.norm();
  if (length < 1e-9) return std::nullopt;
  const Eigen::Vector2d u = along / length;
  const Eigen::Vector2d rel = position - edge.from;
  return EdgePlacement{u.dot(rel), u.x() * rel.y() - u.y() * rel.x()};  // cross > 0: left
}

bool AlongEdge(const EdgeGeometry& edge, const Eigen::Vector2d& observer, double margin_m) {
  const Eigen::Vector2d along = edge.to - edge.from;
  const double squared = along.squaredNorm();
  const double t = squared > 0 ? std::clamp((observer - edge.from).dot(along) / squared, 0.0, 1.0) : 0.0;
  return (edge.from + t * along - observer).norm() <= margin_m;
}

int8_t TravelSign(const EdgeGeometry& edge, const Eigen::Vector2d& direction) {
  return (edge.to - edge.from).dot(direction) >= 0 ? 1 : -1;
}

int8_t VisibilityFlag(bool seen_away, bool seen_towards) {
  if (seen_away && !seen_towards) return 1;
  if (seen_towards && !seen_away) return -1;
  return 0;
}

}  // namespace placegraph::mapping::edge_objects
