#include "service/mapping/grid_forks/corridor_regions.h"

#include <queue>

namespace placegraph::mapping::grid_forks {

CorridorRegions::CorridorRegions(const FreeSpaceGrid& grid, const std::vector<float>& clearance,
                                 const std::vector<GridCell>& skeleton, double min_clearance_m, double spacing_m,
                                 double max_width_m, double min_aspect)
    : grid_(grid), piece_(grid.free.size(), -1) {
  const auto passable = [&](GridCell c) { return grid.IsFree(c) && clearance[grid.Index(c)] >= min_clearance_m; };
  int32_t pieces = 0;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      if (piece_[grid.Index({x, y})] >= 0 || !passable({x, y})) continue;
      std::queue<GridCell> frontier;
      frontier.push({x, y});
      piece_[grid.Index({x, y})] = pieces;
      while (!frontier.empty()) {
        const GridCell c = frontier.front();
        frontier.pop();
        for (const GridCell n : {GridCell{c.x + 1, c.y}, GridCell{c.x - 1, c.y}, GridCell{c.x, c.y + 1}, GridCell{c.x, c.y - 1}}) {
          if (!passable(n) || piece_[grid.Index(n)] >= 0) continue;
          piece_[grid.Index(n)] = pieces;
          frontier.push(n);
        }
      }
      ++pieces;
    }
  }
  std::vector<double> clearance_sum(static_cast<size_t>(pieces), 0.0);
  std::vector<int> count(static_cast<size_t>(pieces), 0);
  for (const GridCell c : skeleton) {
    const int32_t p = grid.Contains(c) ? piece_[grid.Index(c)] : -1;
    if (p < 0) continue;
    clearance_sum[static_cast<size_t>(p)] += clearance[grid.Index(c)];
    ++count[static_cast<size_t>(p)];
  }
  is_corridor_.assign(static_cast<size_t>(pieces), 0);
  for (size_t p = 0; p < is_corridor_.size(); ++p) {
    if (count[p] == 0) continue;
    const double width = 2.0 * clearance_sum[p] / count[p];
    const double length = count[p] * spacing_m;
    is_corridor_[p] = width <= max_width_m && length >= min_aspect * width ? 1 : 0;
  }
}

bool CorridorRegions::InCorridor(GridCell c) const {
  if (!grid_.Contains(c)) return false;
  const int32_t p = piece_[grid_.Index(c)];
  return p >= 0 && is_corridor_[static_cast<size_t>(p)] != 0;
}

}  // namespace placegraph::mapping::grid_forks
