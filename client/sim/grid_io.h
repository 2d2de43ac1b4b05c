// Occupancy grids from and to files: ROS map_server maps (YAML + PGM/PNG) and the
// benchmark's PNG floor plans. World loading and the placegraph-sim tool call these.
#ifndef PLACEGRAPH_CLIENT_SIM_GRID_IO_H_
#define PLACEGRAPH_CLIENT_SIM_GRID_IO_H_

#include <filesystem>

#include "client/sim/grey_image.h"
#include "client/sim/occupancy_grid.h"
#include "service/core/status.h"

namespace placegraph::sim {

// Loads a map_server map: the YAML and the image it names (relative to the YAML's
// folder). Pixels map to cells with map_server's trinary rule. NOT_FOUND for a missing
// file, INVALID_ARGUMENT for a bad field or image; messages name the file.
Result<OccupancyGrid> LoadMapYaml(const std::filesystem::path& yaml_path);

// Writes `yaml_path` and a PGM beside it (same stem, ".pgm"): free 254, occupied 0,
// unknown 205, the values map_saver writes, so the map loads back identically.
Status WriteMapYaml(const OccupancyGrid& grid, const std::filesystem::path& yaml_path);

// The benchmark floor plans' convention: pixel >= 250 free, anything else occupied.
inline constexpr int kFloorPlanFreeMin = 250;
inline constexpr double kFloorPlanResolution = 0.05;  // metres per pixel, hard-coded by the benchmark

// Loads a floor-plan image with origin (0, 0) at its lower-left corner.
Result<OccupancyGrid> LoadFloorPlan(const std::filesystem::path& image_path,
                                    double resolution = kFloorPlanResolution);

// The grid geometry of an image of this size (row 0 of the image is the top row).
GridGeometry GeometryForImage(const GreyImage& image, double resolution,
                              const Eigen::Vector2d& origin = Eigen::Vector2d::Zero());

// The cell an image pixel covers, flipping the image's top-down rows.
inline CellIndex CellOfPixel(const GreyImage& image, int column, int row) {
  return {column, image.height - 1 - row};
}

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_GRID_IO_H_
