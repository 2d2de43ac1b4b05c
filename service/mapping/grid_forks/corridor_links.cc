#include "service/mapping/grid_forks/corridor_links.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <utility>

namespace placegraph::mapping::grid_forks {
namespace {

constexpr size_t kNobody = std::numeric_limits<size_t>::max();
constexpr int kSnapCells = 10;  // a fork off the passable cells starts from one this near

struct Reached {
  double distance = std::numeric_limits<double>::infinity();
  size_t owner = kNobody;
  float narrowest = std::numeric_limits<float>::infinity();  // clearance along the way
};

}  // namespace

std::vector<CorridorLink> LinkForks(const FreeSpaceGrid& grid, const std::vector<float>& clearance,
                                    const std::vector<Eigen::Vector2d>& forks, double min_width_m) {
  const float min_clearance = static_cast<float>(0.5 * min_width_m);
  const auto passable = [&](GridCell c) { return grid.IsFree(c) && clearance[grid.Index(c)] >= min_clearance; };
  std::vector<Reached> reached(grid.free.size());
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (size_t f = 0; f < forks.size(); ++f) {
    const GridCell c = grid.CellOf(forks[f]);
    // The passable cell nearest the fork.
    GridCell best{-1, -1};
    int best_d2 = std::numeric_limits<int>::max();
    for (int dy = -kSnapCells; dy <= kSnapCells; ++dy) {
      for (int dx = -kSnapCells; dx <= kSnapCells; ++dx) {
        const GridCell n{c.x + dx, c.y + dy};
        if (dx * dx + dy * dy < best_d2 && passable(n)) {
          best = n;
          best_d2 = dx * dx + dy * dy;
        }
      }
    }
    if (best.x < 0) continue;
    Reached& r = reached[grid.Index(best)];
    if (r.owner != kNobody) continue;  // two forks on one cell: the first keeps it
    r = {0.0, f, clearance[grid.Index(best)]};
    queue.push({0.0, grid.Index(best)});
  }
  const double res = grid.resolution;
  const int dxs[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dys[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!queue.empty()) {
    const auto [d, index] = queue.top();
    queue.pop();
    if (d > reached[index].distance) continue;
    const GridCell c{static_cast<int>(index % grid.width), static_cast<int>(index / grid.width)};
    for (int k = 0; k < 8; ++k) {
      const GridCell n{c.x + dxs[k], c.y + dys[k]};
      if (!passable(n)) continue;
      const size_t ni = grid.Index(n);
      const double nd = d + (k < 4 ? res : res * std::sqrt(2.0));
      if (nd < reached[ni].distance) {
        reached[ni] = {nd, reached[index].owner, std::min(reached[index].narrowest, clearance[ni])};
        queue.push({nd, ni});
      }
    }
  }
  // Where two regions touch: a link through that pair of cells.
  std::map<std::pair<size_t, size_t>, CorridorLink> links;
  for (int y = 0; y < grid.height; ++y) {
    for (int x = 0; x < grid.width; ++x) {
      const Reached& a = reached[grid.Index({x, y})];
      if (a.owner == kNobody) continue;
      for (const int k : {0, 2, 4, 5}) {  // east, north, north-east, south-east: each pair once
        const GridCell n{x + dxs[k], y + dys[k]};
        if (!grid.Contains(n)) continue;
        const Reached& b = reached[grid.Index(n)];
        if (b.owner == kNobody || b.owner == a.owner) continue;
        const double length = a.distance + b.distance + (k < 4 ? res : res * std::sqrt(2.0));
        const std::pair<size_t, size_t> key = std::minmax(a.owner, b.owner);
        auto it = links.find(key);
        if (it == links.end() || length < it->second.length_m) {
          links[key] = {key.first, key.second, length, 2.0 * std::min(a.narrowest, b.narrowest)};
        }
      }
    }
  }
  std::vector<CorridorLink> out;
  out.reserve(links.size());
  for (const auto& [key, link] : links) out.push_back(link);
  return out;
}

}  // namespace placegraph::mapping::grid_forks
