#include "service/mapping/grid_forks/free_space_grid.h"

#include <cmath>

namespace placegraph::mapping::grid_forks {

Status FreeSpaceGrid::Validate() const {
  if (width <= 0 || height <= 0) return InvalidArgument("the grid must have cells (width and height > 0)");
  if (!(resolution > 0.0) || !std::isfinite(resolution)) return InvalidArgument("the resolution must be > 0");
  if (free.size() != static_cast<size_t>(width) * static_cast<size_t>(height)) {
    return InvalidArgument("the grid holds " + std::to_string(free.size()) + " cells, not width x height");
  }
  return Status::Ok();
}

GridCell FreeSpaceGrid::CellOf(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = (p - origin) / resolution;
  return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
}

Eigen::Vector2d FreeSpaceGrid::CentreOf(GridCell c) const {
  return origin + resolution * Eigen::Vector2d(c.x + 0.5, c.y + 0.5);
}

}  // namespace placegraph::mapping::grid_forks
