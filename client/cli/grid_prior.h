// A building's grid turned into its prior junction layer: the occupancy grid read from a ROS map
// or a floor plan, the forks the grid fork detector finds in it. `placegraph import-grid` sends
// the result to the daemon; `placegraph-eval import-grid` scores it against a plan's truth.
#ifndef PLACEGRAPH_CLIENT_CLI_GRID_PRIOR_H_
#define PLACEGRAPH_CLIENT_CLI_GRID_PRIOR_H_

#include <filesystem>
#include <optional>

#include "client/sim/occupancy_grid.h"
#include "service/core/status.h"
#include "service/mapping/grid_forks/fork_detector.h"

namespace placegraph::cli {

// The detector's view of a grid: free cells free, occupied and unknown ones walls.
mapping::grid_forks::FreeSpaceGrid FreeSpaceOf(const sim::OccupancyGrid& grid);

// A ROS map_server YAML (".yaml"/".yml", its image beside it), or a floor-plan image at
// `resolution` metres per pixel (the benchmark's 0.05 when not given; a YAML has its own and
// `resolution` must then be empty). Errors: the loaders' (NOT_FOUND, INVALID_ARGUMENT naming the file).
Result<sim::OccupancyGrid> LoadBuildingGrid(const std::filesystem::path& file, std::optional<double> resolution);

// The forks of `grid` (mapping::grid_forks::DetectForks on FreeSpaceOf(grid)).
Result<mapping::grid_forks::ForkMap> DetectGridForks(const sim::OccupancyGrid& grid,
                                                     const mapping::grid_forks::GridForkOptions& options);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_GRID_PRIOR_H_
