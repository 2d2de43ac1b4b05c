// Distance from every free cell to the nearest non-free cell (metres, 8-neighbour chamfer),
// computed once per world. Object placement uses it to put furniture near walls.
#ifndef PLACEGRAPH_CLIENT_SIM_WALL_DISTANCE_H_
#define PLACEGRAPH_CLIENT_SIM_WALL_DISTANCE_H_

#include <cstdint>
#include <vector>

#include "client/sim/occupancy_grid.h"

namespace placegraph::sim {

// Distance from every cell to the nearest source cell (`is_source` non-zero; metres,
// row-major); cells outside the grid count as sources. Two-pass chamfer with steps 1 and
// sqrt(2): within 8 % of the Euclidean distance.
std::vector<float> DistanceToSources(const std::vector<uint8_t>& is_source, const GridGeometry& geometry);

// DistanceToSources with every non-free cell a source: 0 on walls.
std::vector<float> WallDistance(const OccupancyGrid& grid);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_WALL_DISTANCE_H_
