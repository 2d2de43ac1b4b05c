// A simulated world: occupancy grid, ground-truth room labels, rooms and landmarks, built
// from a generated building, a ROS YAML map or a benchmark floor plan. The fleet runs in it.
#ifndef PLACEGRAPH_CLIENT_SIM_WORLD_H_
#define PLACEGRAPH_CLIENT_SIM_WORLD_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "client/sim/building_generator.h"
#include "client/sim/landmarks.h"
#include "client/sim/occupancy_grid.h"
#include "client/sim/room_labels.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct World {
  std::string name;
  OccupancyGrid grid;
  RoomLabelImage labels;                     // same geometry as grid
  std::vector<Room> rooms;                   // one per label 1..N
  std::vector<Landmark> landmarks;           // ids 1..N, landmarks[id - 1]
  std::vector<GeneratedJunction> junctions;  // generated worlds only
};

// A generated building named "generated-<seed>".
Result<World> MakeGeneratedWorld(const BuildingOptions& building, const LandmarkOptions& landmarks);

// A map_server map. Without a label image its rooms are the free-space components of at
// least 1 m² (kind UNKNOWN); `label_image` follows the benchmark's ground-truth rule.
Result<World> LoadYamlWorld(const std::filesystem::path& yaml_path, const LandmarkOptions& landmarks,
                            const std::optional<std::filesystem::path>& label_image = std::nullopt);

// A benchmark floor plan (grid_io.h rule) with its ground truth, when given, else rooms as
// free-space components. The world is named after the image's stem.
Result<World> LoadFloorPlanWorld(const std::filesystem::path& image_path, const LandmarkOptions& landmarks,
                                 const std::optional<std::filesystem::path>& ground_truth = std::nullopt,
                                 double resolution = 0.05);

// "<dir>/<name>_gt_segmentation.png" for "<dir>/<name>.png".
std::filesystem::path GroundTruthPathFor(const std::filesystem::path& image_path);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_WORLD_H_
