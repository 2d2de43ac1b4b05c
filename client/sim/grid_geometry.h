// Where a raster sits in the world: size in cells, metres per cell, and the world position
// of the lower-left corner of cell (0, 0). Shared by the occupancy grid and the room labels.
#ifndef PLACEGRAPH_CLIENT_SIM_GRID_GEOMETRY_H_
#define PLACEGRAPH_CLIENT_SIM_GRID_GEOMETRY_H_

#include <array>
#include <cstddef>

#include <Eigen/Core>

namespace placegraph::sim {

// Cell x grows with world x, cell y with world y (row 0 is the bottom row, as in ROS
// maps once the image is flipped).
struct CellIndex {
  int x = 0;
  int y = 0;
  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

// The 4-connected neighbours of a cell (east, west, north, south), possibly outside a grid.
inline std::array<CellIndex, 4> FourNeighbours(CellIndex c) {
  return {CellIndex{c.x + 1, c.y}, CellIndex{c.x - 1, c.y}, CellIndex{c.x, c.y + 1}, CellIndex{c.x, c.y - 1}};
}

struct GridGeometry {
  int width = 0;                                    // cells along x
  int height = 0;                                   // cells along y
  double resolution = 0.05;                         // metres per cell
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // world position of cell (0,0)'s lower-left corner

  size_t num_cells() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  bool Contains(CellIndex c) const { return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height; }
  // Row-major index; the cell must be inside.
  size_t Index(CellIndex c) const {
    return static_cast<size_t>(c.y) * static_cast<size_t>(width) + static_cast<size_t>(c.x);
  }
  CellIndex CellAt(size_t index) const {
    return {static_cast<int>(index % static_cast<size_t>(width)),
            static_cast<int>(index / static_cast<size_t>(width))};
  }
  // The cell holding a world point (may be outside the grid).
  CellIndex WorldToCell(const Eigen::Vector2d& p) const;
  // The world position of a cell's centre.
  Eigen::Vector2d CellToWorld(CellIndex c) const;
  friend bool operator==(const GridGeometry&, const GridGeometry&) = default;
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_GRID_GEOMETRY_H_
