// Map points for the simulated robots' feature tracker: placed on wall cells that border
// free space, each with a stable id and a 256-bit descriptor. World building calls it.
#ifndef PLACEGRAPH_CLIENT_SIM_LANDMARKS_H_
#define PLACEGRAPH_CLIENT_SIM_LANDMARKS_H_

#include <array>
#include <cstdint>
#include <vector>

#include "client/sim/occupancy_grid.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct Landmark {
  uint64_t id = 0;                           // 1..N, in row-major order of their cells
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the wall cell's centre
  CellIndex cell;                            // the wall cell
  CellIndex anchor;                          // the free 4-neighbour it faces: where sight lines end
  std::array<uint8_t, core::kDescriptorBytes> descriptor{};
};

struct LandmarkOptions {
  double per_metre_of_wall = 1.0;  // landmarks per metre of wall face bordering free space
  uint64_t seed = 1;               // chooses the wall cells and the descriptors

  // Names the broken rule: per_metre_of_wall >= 0.
  Status Validate() const;
};

// Every wall face is a candidate: a non-free cell and one free 4-neighbour (a thin wall
// has a face on each side). Each stands for one cell length of wall, so
// round(per_metre * faces * resolution) of them are drawn without replacement.
// Same grid and options give the same landmarks.
std::vector<Landmark> PlaceLandmarks(const OccupancyGrid& grid, const LandmarkOptions& options);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_LANDMARKS_H_
