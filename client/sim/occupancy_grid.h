// A 2D occupancy grid of free / occupied / unknown cells: the simulated robots' world.
// Loaded from maps and floor plans (grid_io.h) or made by the building generator.
#ifndef PLACEGRAPH_CLIENT_SIM_OCCUPANCY_GRID_H_
#define PLACEGRAPH_CLIENT_SIM_OCCUPANCY_GRID_H_

#include <cstdint>
#include <vector>

#include "client/sim/grid_geometry.h"

namespace placegraph::sim {

enum class CellState : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(const GridGeometry& geometry, CellState fill);

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }
  double resolution() const { return geometry_.resolution; }
  const Eigen::Vector2d& origin() const { return geometry_.origin; }

  bool Contains(CellIndex c) const { return geometry_.Contains(c); }
  // The cell must be inside the grid.
  CellState at(CellIndex c) const { return cells_[geometry_.Index(c)]; }
  void set(CellIndex c, CellState state) { cells_[geometry_.Index(c)] = state; }
  // False outside the grid, so callers can probe neighbours without bounds checks.
  bool IsFree(CellIndex c) const { return Contains(c) && at(c) == CellState::kFree; }

  CellIndex WorldToCell(const Eigen::Vector2d& p) const { return geometry_.WorldToCell(p); }
  Eigen::Vector2d CellToWorld(CellIndex c) const { return geometry_.CellToWorld(c); }

  // Row-major, row 0 at the bottom (world y = origin.y).
  const std::vector<CellState>& cells() const { return cells_; }
  std::vector<CellState>& mutable_cells() { return cells_; }
  size_t CountCells(CellState state) const;

  friend bool operator==(const OccupancyGrid&, const OccupancyGrid&) = default;

 private:
  GridGeometry geometry_;
  std::vector<CellState> cells_;
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_OCCUPANCY_GRID_H_
