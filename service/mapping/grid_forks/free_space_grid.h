// A building's occupancy grid as the fork detector reads it: which cells a robot may stand on.
// The import-grid CLI fills it from a ROS map or a floor plan; the detector never sees image files.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FREE_SPACE_GRID_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FREE_SPACE_GRID_H_

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "service/core/status.h"

namespace placegraph::mapping::grid_forks {

struct GridCell {
  int x = 0;
  int y = 0;
  friend bool operator==(const GridCell&, const GridCell&) = default;
};

struct FreeSpaceGrid {
  int width = 0;                                     // cells along x
  int height = 0;                                    // cells along y
  double resolution = 0.05;                          // metres per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world position of cell (0, 0)'s lower-left corner
  std::vector<uint8_t> free;                         // row-major, row 0 at the bottom: 1 free, 0 occupied or unknown

  // Names the broken rule: positive size and resolution, one value per cell.
  Status Validate() const;

  bool Contains(GridCell c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  size_t Index(GridCell c) const { return static_cast<size_t>(c.y) * static_cast<size_t>(width) + c.x; }
  // False outside the grid.
  bool IsFree(GridCell c) const { return Contains(c) && free[Index(c)] != 0; }
  GridCell CellOf(const Eigen::Vector2d& p) const;
  Eigen::Vector2d CentreOf(GridCell c) const;
};

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FREE_SPACE_GRID_H_
