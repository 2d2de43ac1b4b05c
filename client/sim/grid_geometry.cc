#include "client/sim/grid_geometry.h"

#include <cmath>

namespace placegraph::sim {

CellIndex GridGeometry::WorldToCell(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = (p - origin) / resolution;
  return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
}

Eigen::Vector2d GridGeometry::CellToWorld(CellIndex c) const {
  return origin + resolution * Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
}

}  // namespace placegraph::sim
