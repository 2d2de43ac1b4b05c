// What the sim tests share: where the real floor plans are (../shared/data), a small
// generated building that plans fast, hand-carved grids, and a self-cleaning temporary folder.
#ifndef PLACEGRAPH_CLIENT_SIM_SIM_TEST_DATA_H_
#define PLACEGRAPH_CLIENT_SIM_SIM_TEST_DATA_H_

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <random>
#include <string>

#include "client/sim/building_generator.h"
#include "client/sim/occupancy_grid.h"
#include "client/sim/world.h"

namespace placegraph::sim::testing {

// $PLACEGRAPH_SHARED_DIR/data/floorplans, else ${PLACEGRAPH_SOURCE_DIR}/../shared/...;
// nullopt when neither leads to the folder (tests then skip).
inline std::optional<std::filesystem::path> FloorPlanDir() {
  std::filesystem::path shared;
  if (const char* dir = std::getenv("PLACEGRAPH_SHARED_DIR")) {
    shared = dir;
  } else if (const char* source = std::getenv("PLACEGRAPH_SOURCE_DIR")) {
    shared = std::filesystem::path(source) / ".." / "shared";
  } else {
    return std::nullopt;
  }
  std::filesystem::path plans = shared / "data" / "floorplans";
  std::error_code ec;
  if (!std::filesystem::is_directory(plans, ec)) return std::nullopt;
  return plans;
}

// 48 m x 36 m at 0.1 m per cell: every junction type, about fifty rooms, quick to plan in.
inline BuildingOptions SmallBuildingOptions(uint64_t seed = 1) {
  BuildingOptions o;
  o.width_m = 48.0;
  o.height_m = 36.0;
  o.resolution_m = 0.1;
  o.seed = seed;
  return o;
}

// A grid of `width_m` x `height_m` metres, all occupied; carve free space into it.
inline OccupancyGrid SolidGrid(double width_m, double height_m, double resolution = 0.05) {
  GridGeometry g;
  g.width = static_cast<int>(width_m / resolution + 0.5);
  g.height = static_cast<int>(height_m / resolution + 0.5);
  g.resolution = resolution;
  return OccupancyGrid(g, CellState::kOccupied);
}

// Frees every cell whose centre lies in the box [lo, hi] (world metres).
inline void CarveFree(OccupancyGrid& grid, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Eigen::Vector2d c = grid.CellToWorld({x, y});
      if (c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y()) grid.set({x, y}, CellState::kFree);
    }
  }
}

// The generated world of SmallBuildingOptions(seed) with default landmarks, built once per
// seed and process; tests share it read-only.
inline const World& SmallWorld(uint64_t seed) {
  static std::map<uint64_t, World> worlds;
  auto it = worlds.find(seed);
  if (it == worlds.end()) {
    Result<World> w = MakeGeneratedWorld(SmallBuildingOptions(seed), LandmarkOptions{});
    if (!w.ok()) {
      std::fprintf(stderr, "small building %llu: %s\n", static_cast<unsigned long long>(seed),
                   w.status().ToString().c_str());
      std::abort();
    }
    it = worlds.emplace(seed, std::move(w).value()).first;
  }
  return it->second;
}

class TempDir {
 public:
  TempDir()
      : path_(std::filesystem::temp_directory_path() /
              ("placegraph_sim_" + std::to_string(std::random_device{}()) + std::to_string(std::random_device{}()))) {
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace placegraph::sim::testing

#endif  // PLACEGRAPH_CLIENT_SIM_SIM_TEST_DATA_H_
