// Detects a building's forks offline from its occupancy grid (semantic-fork-topology, "Experiment
// 2"): skeleton candidates scan for roads, candidates with a fork merge into typed forks, and
// forks are linked along the corridors between them. placegraph import-grid and placegraph-eval
// import-grid call it; the result becomes the map's prior junction layer.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FORK_DETECTOR_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FORK_DETECTOR_H_

#include <vector>

#include "service/core/status.h"
#include "service/mapping/grid_forks/corridor_links.h"
#include "service/mapping/grid_forks/fork_merge.h"
#include "service/mapping/grid_forks/free_space_grid.h"
#include "service/mapping/grid_forks/grid_fork_options.h"

namespace placegraph::mapping::grid_forks {

struct ForkMap {
  std::vector<GridFork> forks;
  std::vector<CorridorLink> corridors;  // indices into forks
};

// INVALID_ARGUMENT when the grid or the options do not validate.
Result<ForkMap> DetectForks(const FreeSpaceGrid& grid, const GridForkOptions& options);

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_FORK_DETECTOR_H_
