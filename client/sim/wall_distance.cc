#include "client/sim/wall_distance.h"

#include <algorithm>
#include <limits>
#include <numbers>

namespace placegraph::sim {

std::vector<float> DistanceToSources(const std::vector<uint8_t>& is_source, const GridGeometry& geometry) {
  const int w = geometry.width;
  const int h = geometry.height;
  const float straight = static_cast<float>(geometry.resolution);
  const float diagonal = static_cast<float>(geometry.resolution * std::numbers::sqrt2);
  std::vector<float> d(is_source.size(), std::numeric_limits<float>::max());
  const auto at = [&](int x, int y) -> float {
    // Outside the grid is a wall half a cell beyond the border.
    if (x < 0 || y < 0 || x >= w || y >= h) return 0.f;
    return d[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
  };
  for (size_t i = 0; i < d.size(); ++i) {
    if (is_source[i] != 0) d[i] = 0.f;
  }
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      float& v = d[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
      if (v == 0.f) continue;
      v = std::min({v, at(x - 1, y) + straight, at(x, y - 1) + straight, at(x - 1, y - 1) + diagonal,
                    at(x + 1, y - 1) + diagonal});
    }
  }
  for (int y = h - 1; y >= 0; --y) {
    for (int x = w - 1; x >= 0; --x) {
      float& v = d[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)];
      if (v == 0.f) continue;
      v = std::min({v, at(x + 1, y) + straight, at(x, y + 1) + straight, at(x + 1, y + 1) + diagonal,
                    at(x - 1, y + 1) + diagonal});
    }
  }
  return d;
}

std::vector<float> WallDistance(const OccupancyGrid& grid) {
  std::vector<uint8_t> walls(grid.cells().size());
  for (size_t i = 0; i < walls.size(); ++i) walls[i] = grid.cells()[i] != CellState::kFree ? 1 : 0;
  return DistanceToSources(walls, grid.geometry());
}

}  // namespace placegraph::sim
