#include "client/cli/grid_prior.h"

#include <string>

#include "client/sim/grid_io.h"

namespace placegraph::cli {

mapping::grid_forks::FreeSpaceGrid FreeSpaceOf(const sim::OccupancyGrid& grid) {
  mapping::grid_forks::FreeSpaceGrid free;
  free.width = grid.width();
  free.height = grid.height();
  free.resolution = grid.resolution();
  free.origin = grid.origin();
  free.free.resize(grid.cells().size());
  for (size_t i = 0; i < grid.cells().size(); ++i) free.free[i] = grid.cells()[i] == sim::CellState::kFree ? 1 : 0;
  return free;
}

Result<sim::OccupancyGrid> LoadBuildingGrid(const std::filesystem::path& file, std::optional<double> resolution) {
  const std::string ext = file.extension().string();
  if (ext == ".yaml" || ext == ".yml") {
    if (resolution) return InvalidArgument("--resolution is for floor-plan images; " + file.string() + " has its own");
    return sim::LoadMapYaml(file);
  }
  const double r = resolution.value_or(sim::kFloorPlanResolution);
  if (!(r > 0.0)) return InvalidArgument("the resolution must be > 0 metres per pixel");
  return sim::LoadFloorPlan(file, r);
}

Result<mapping::grid_forks::ForkMap> DetectGridForks(const sim::OccupancyGrid& grid,
                                                     const mapping::grid_forks::GridForkOptions& options) {
  return mapping::grid_forks::DetectForks(FreeSpaceOf(grid), options);
}

}  // namespace placegraph::cli
