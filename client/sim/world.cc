#include "client/sim/world.h"

#include "client/sim/grid_io.h"

namespace placegraph::sim {
namespace {

// Labels (from a ground-truth image or free-space components), rooms and landmarks on a
// loaded grid.
Result<World> CompleteLoadedWorld(std::string name, OccupancyGrid grid, const LandmarkOptions& landmarks,
                                  const std::optional<std::filesystem::path>& label_image) {
  if (Status s = landmarks.Validate(); !s.ok()) return s;
  World world;
  world.name = std::move(name);
  if (label_image) {
    Result<RoomLabelImage> labels = LoadGroundTruthRooms(*label_image, grid.geometry());
    if (!labels.ok()) return labels.status();
    world.labels = std::move(labels).value();
  } else {
    std::vector<uint8_t> mask(grid.cells().size());
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = grid.cells()[i] == CellState::kFree ? 1 : 0;
    world.labels = LabelComponents(mask, grid.geometry(), kMinRoomAreaM2);
  }
  world.rooms = RoomsForLabels(world.labels, RoomKind::kUnknown, "room");
  world.grid = std::move(grid);
  world.landmarks = PlaceLandmarks(world.grid, landmarks);
  return world;
}

}  // namespace

Result<World> MakeGeneratedWorld(const BuildingOptions& building, const LandmarkOptions& landmarks) {
  if (Status s = landmarks.Validate(); !s.ok()) return s;
  Result<GeneratedBuilding> generated = GenerateBuilding(building);
  if (!generated.ok()) return generated.status();
  World world;
  world.name = "generated-" + std::to_string(building.seed);
  world.grid = std::move(generated->grid);
  world.labels = std::move(generated->labels);
  world.rooms = std::move(generated->rooms);
  world.junctions = std::move(generated->junctions);
  world.landmarks = PlaceLandmarks(world.grid, landmarks);
  return world;
}

Result<World> LoadYamlWorld(const std::filesystem::path& yaml_path, const LandmarkOptions& landmarks,
                            const std::optional<std::filesystem::path>& label_image) {
  Result<OccupancyGrid> grid = LoadMapYaml(yaml_path);
  if (!grid.ok()) return grid.status();
  return CompleteLoadedWorld(yaml_path.stem().string(), std::move(grid).value(), landmarks, label_image);
}

Result<World> LoadFloorPlanWorld(const std::filesystem::path& image_path, const LandmarkOptions& landmarks,
                                 const std::optional<std::filesystem::path>& ground_truth, double resolution) {
  Result<OccupancyGrid> grid = LoadFloorPlan(image_path, resolution);
  if (!grid.ok()) return grid.status();
  return CompleteLoadedWorld(image_path.stem().string(), std::move(grid).value(), landmarks, ground_truth);
}

std::filesystem::path GroundTruthPathFor(const std::filesystem::path& image_path) {
  return image_path.parent_path() / (image_path.stem().string() + "_gt_segmentation.png");
}

}  // namespace placegraph::sim
