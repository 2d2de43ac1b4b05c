// Distance to the nearest wall over a free-space grid, and the skeleton candidates on its ridge:
// the points of the paper's "keyframes along the trajectory" when there is no trajectory, only a map.
// DetectForks scans for roads from the candidates.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_WALL_CLEARANCE_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_WALL_CLEARANCE_H_

#include <vector>

#include "service/mapping/grid_forks/free_space_grid.h"

namespace placegraph::mapping::grid_forks {

// Metres from each cell's centre to the nearest non-free cell (0 on walls; cells outside the
// grid count as walls), row-major like the grid. The grid must validate.
std::vector<float> WallClearance(const FreeSpaceGrid& grid);

// Free cells on the ridge of the clearance (at least as far from walls as both neighbours along
// one of 4 directions: the free-space skeleton) with clearance >= `min_clearance_m`, thinned to
// the farthest-from-walls cell per square of `spacing_m`. A ridge cell counts only when the walls
// nearest its two neighbours across the ridge are at least `min_feature_angle_deg` apart as seen
// from it: that keeps the skeleton between facing walls (corridors, doorways, dead ends) and
// prunes the branches running into every convex room corner, where the two walls meet at 90°.
std::vector<GridCell> SkeletonCandidates(const FreeSpaceGrid& grid, const std::vector<float>& clearance,
                                         double min_clearance_m, double spacing_m, double min_feature_angle_deg);

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_WALL_CLEARANCE_H_
