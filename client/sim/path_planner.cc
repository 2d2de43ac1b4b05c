#include "client/sim/path_planner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <queue>
#include <sstream>

namespace placegraph::sim {
namespace {

// Integer step costs keep the search exactly reproducible; 1414/1000 is within 0.02 % of
// sqrt(2) and below it, so the octile heuristic stays admissible.
constexpr int64_t kStraightCost = 1000;
constexpr int64_t kDiagonalCost = 1414;

int64_t OctileHeuristic(CellIndex a, CellIndex b) {
  const int64_t dx = std::abs(a.x - b.x);
  const int64_t dy = std::abs(a.y - b.y);
  return kStraightCost * std::max(dx, dy) + (kDiagonalCost - kStraightCost) * std::min(dx, dy);
}

struct OpenEntry {
  int64_t f;
  int64_t h;
  uint32_t index;
  // Smallest f first, then smallest h (deeper nodes), then lowest index: a total order,
  // so the path never depends on the heap's implementation.
  bool operator<(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return index > o.index;
  }
};

std::string Describe(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace

Status PathPlannerOptions::Validate() const {
  if (!(robot_radius_m >= 0.0)) return InvalidArgument("robot_radius_m must be >= 0");
  return Status::Ok();
}

PathPlanner::PathPlanner(const OccupancyGrid& grid, const PathPlannerOptions& options)
    : geometry_(grid.geometry()), options_(options), traversable_(grid.geometry().num_cells(), 1) {
  assert(options.Validate().ok());
  const auto blocked = [&](CellIndex c) {
    const CellState s = grid.at(c);
    return s == CellState::kOccupied || (options_.unknown_is_obstacle && s == CellState::kUnknown);
  };
  // The disc of cell offsets whose square comes closer than the radius to a cell centre.
  const double r = options_.robot_radius_m / geometry_.resolution;
  const int reach = static_cast<int>(std::ceil(r + 0.5));
  std::vector<CellIndex> disc;
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double ax = std::max(0.0, std::abs(dx) - 0.5);
      const double ay = std::max(0.0, std::abs(dy) - 0.5);
      if (ax * ax + ay * ay < r * r || (dx == 0 && dy == 0)) disc.push_back({dx, dy});
    }
  }
  for (int y = 0; y < geometry_.height; ++y) {
    for (int x = 0; x < geometry_.width; ++x) {
      if (!blocked({x, y})) continue;
      traversable_[geometry_.Index({x, y})] = 0;
      // Only obstacle cells on a border with non-blocked space can inflate anything new.
      bool border = false;
      for (const CellIndex n : FourNeighbours({x, y})) {
        if (grid.Contains(n) && !blocked(n)) border = true;
      }
      if (!border) continue;
      for (const CellIndex d : disc) {
        const CellIndex n{x + d.x, y + d.y};
        if (geometry_.Contains(n)) traversable_[geometry_.Index(n)] = 0;
      }
    }
  }
}

bool PathPlanner::SegmentIsTraversable(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double length = (b - a).norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / (0.25 * geometry_.resolution))));
  for (int i = 0; i <= samples; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / samples);
    if (!IsTraversable(geometry_.WorldToCell(p))) return false;
  }
  return true;
}

Result<std::vector<Eigen::Vector2d>> PathPlanner::Plan(const Eigen::Vector2d& start,
                                                       const Eigen::Vector2d& goal) const {
  const CellIndex s = geometry_.WorldToCell(start);
  const CellIndex g = geometry_.WorldToCell(goal);
  if (!IsTraversable(s)) return InvalidArgument("start " + Describe(start) + " is not traversable");
  if (!IsTraversable(g)) return InvalidArgument("goal " + Describe(goal) + " is not traversable");

  const size_t n = geometry_.num_cells();
  constexpr int64_t kUnseen = INT64_MAX;
  constexpr uint32_t kNoParent = UINT32_MAX;
  std::vector<int64_t> cost(n, kUnseen);
  std::vector<uint32_t> parent(n, kNoParent);
  std::vector<uint8_t> closed(n, 0);
  std::priority_queue<OpenEntry> open;
  const uint32_t start_index = static_cast<uint32_t>(geometry_.Index(s));
  const uint32_t goal_index = static_cast<uint32_t>(geometry_.Index(g));
  cost[start_index] = 0;
  open.push({OctileHeuristic(s, g), OctileHeuristic(s, g), start_index});
  bool found = false;
  while (!open.empty()) {
    const OpenEntry e = open.top();
    open.pop();
    if (closed[e.index]) continue;
    closed[e.index] = 1;
    if (e.index == goal_index) {
      found = true;
      break;
    }
    const CellIndex c = geometry_.CellAt(e.index);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const CellIndex m{c.x + dx, c.y + dy};
        if (!IsTraversable(m)) continue;
        // No corner cutting: a diagonal step needs both of its orthogonal cells.
        if (dx != 0 && dy != 0 && (!IsTraversable({c.x + dx, c.y}) || !IsTraversable({c.x, c.y + dy}))) continue;
        const uint32_t mi = static_cast<uint32_t>(geometry_.Index(m));
        if (closed[mi]) continue;
        const int64_t next = cost[e.index] + (dx != 0 && dy != 0 ? kDiagonalCost : kStraightCost);
        if (next < cost[mi]) {
          cost[mi] = next;
          parent[mi] = e.index;
          const int64_t h = OctileHeuristic(m, g);
          open.push({next + h, h, mi});
        }
      }
    }
  }
  if (!found) return NotFound("no path from " + Describe(start) + " to " + Describe(goal));

  std::vector<Eigen::Vector2d> path;
  for (uint32_t i = goal_index; i != kNoParent; i = parent[i]) path.push_back(geometry_.CellToWorld(geometry_.CellAt(i)));
  std::reverse(path.begin(), path.end());
  // The exact requested ends replace their cells' centres (same cells, so still traversable).
  path.front() = start;
  if (path.size() == 1) {
    path.push_back(goal);
  } else {
    path.back() = goal;
  }
  if (options_.smooth) path = Shortcut(path);
  return path;
}

std::vector<Eigen::Vector2d> PathPlanner::Shortcut(const std::vector<Eigen::Vector2d>& path) const {
  // Greedy string pulling: from each kept point jump to the furthest point still in
  // straight-line reach. Exact ends replaced the cell centres, so check every segment.
  std::vector<Eigen::Vector2d> out{path.front()};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t j = i + 1;
    while (j + 1 < path.size() && SegmentIsTraversable(path[i], path[j + 1])) ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

}  // namespace placegraph::sim
