// Constructed grids for the fork detector's tests: walls everywhere, corridors and rooms carved free.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_TEST_GRIDS_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_TEST_GRIDS_H_

#include <cmath>

#include "service/mapping/grid_forks/free_space_grid.h"

namespace placegraph::mapping::grid_forks::testing {

// A `w_m` x `h_m` grid of walls at 5 cm.
inline FreeSpaceGrid WallGrid(double w_m, double h_m) {
  FreeSpaceGrid grid;
  grid.resolution = 0.05;
  grid.width = static_cast<int>(std::lround(w_m / grid.resolution));
  grid.height = static_cast<int>(std::lround(h_m / grid.resolution));
  grid.free.assign(static_cast<size_t>(grid.width) * grid.height, 0);
  return grid;
}

// Frees the rectangle [x0, x1] x [y0, y1] (metres).
inline void Carve(FreeSpaceGrid& grid, double x0, double y0, double x1, double y1) {
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const Eigen::Vector2d c = grid.CentreOf({x, y});
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) grid.free[grid.Index({x, y})] = 1;
    }
  }
}

}  // namespace placegraph::mapping::grid_forks::testing

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_TEST_GRIDS_H_
