#include "client/sim/occupancy_grid.h"

#include <algorithm>
#include <cassert>

namespace placegraph::sim {

OccupancyGrid::OccupancyGrid(const GridGeometry& geometry, CellState fill)
    : geometry_(geometry), cells_(geometry.num_cells(), fill) {
  assert(geometry.width >= 0 && geometry.height >= 0 && geometry.resolution > 0.0);
}

size_t OccupancyGrid::CountCells(CellState state) const {
  return static_cast<size_t>(std::count(cells_.begin(), cells_.end(), state));
}

}  // namespace placegraph::sim
