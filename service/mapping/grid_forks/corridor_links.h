// Links the forks of a grid along the free space between them: which forks a robot reaches from
// which without passing another, how long the way is and how narrow it gets. DetectForks calls
// it once the forks are merged; the links become the prior's corridor edges.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_CORRIDOR_LINKS_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_CORRIDOR_LINKS_H_

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "service/mapping/grid_forks/free_space_grid.h"

namespace placegraph::mapping::grid_forks {

struct CorridorLink {
  size_t from = 0;        // fork indices, from < to
  size_t to = 0;
  double length_m = 0.0;  // the shortest way through cells at least min_width_m wide
  double width_m = 0.0;   // the narrowest width along that way (twice the wall clearance)
};

// Grows the forks' regions at once over the free cells whose clearance is at least half
// `min_width_m` (8-neighbour steps), each cell taken by the nearest fork: two forks whose regions
// touch are linked, by the shortest way through the touching cells. Forks on no such cell get no
// link. `clearance` is WallClearance(grid).
std::vector<CorridorLink> LinkForks(const FreeSpaceGrid& grid, const std::vector<float>& clearance,
                                    const std::vector<Eigen::Vector2d>& forks, double min_width_m);

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_CORRIDOR_LINKS_H_
