#include "service/mapping/grid_forks/road_scan.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace placegraph::mapping::grid_forks {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kOpenSpaceDeg = 270.0;  // one sector wider than this: open space, not a dead end

struct Ray {
  double angle = 0.0;
  double reach = 0.0;
  Eigen::Vector2d hit = Eigen::Vector2d::Zero();
};

double Reach(const FreeSpaceGrid& grid, const Eigen::Vector2d& p, double angle, double limit) {
  const double step = 0.5 * grid.resolution;
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  for (double t = step; t <= limit; t += step) {
    if (!grid.IsFree(grid.CellOf(p + t * d))) return t - step;
  }
  return limit;
}

// The hit points of up to `count` closed rays walking from ray `from` by `step` (O(i-1) or O(i+1)).
std::vector<Eigen::Vector2d> SideColumn(const std::vector<Ray>& rays, const std::vector<bool>& open, int from,
                                        int step, int count) {
  const int n = static_cast<int>(rays.size());
  std::vector<Eigen::Vector2d> column;
  for (int k = 0; k < count; ++k) {
    const int i = ((from + k * step) % n + n) % n;
    if (open[static_cast<size_t>(i)]) break;
    column.push_back(rays[static_cast<size_t>(i)].hit);
  }
  return column;
}

}  // namespace

double IncludedAngle(double a_rad, double b_rad) {
  const double d = std::remainder(a_rad - b_rad, 2.0 * std::numbers::pi);
  return std::abs(d);
}

core::JunctionType TypeOfRoads(const std::vector<Road>& roads, double theta_th1_deg) {
  switch (roads.size()) {
    case 0: return core::JunctionType::kNone;
    case 1: return core::JunctionType::kEnd;
    case 2: {
      const double theta = IncludedAngle(roads[0].direction_rad, roads[1].direction_rad);
      return std::numbers::pi - theta <= theta_th1_deg * kDegree ? core::JunctionType::kNone : core::JunctionType::kL;
    }
    case 3: return core::JunctionType::kT;
    default: return core::JunctionType::kCross;
  }
}

RoadScan ScanRoads(const FreeSpaceGrid& grid, const std::vector<float>& clearance, const Eigen::Vector2d& point,
                   const GridForkOptions& options) {
  assert(options.Validate().ok());
  RoadScan scan;
  const GridCell cell = grid.CellOf(point);
  if (!grid.IsFree(cell)) return scan;
  const double width_here = 2.0 * clearance[grid.Index(cell)];
  const double radius = std::max(options.scan_radius_m, options.scan_width_factor * width_here);
  const double depth = options.road_depth_factor * radius;
  const int n = options.num_rays;
  std::vector<Ray> rays(static_cast<size_t>(n));
  std::vector<bool> open(static_cast<size_t>(n));
  int open_count = 0;
  for (int i = 0; i < n; ++i) {
    Ray& r = rays[static_cast<size_t>(i)];
    r.angle = 2.0 * std::numbers::pi * i / n;
    r.reach = Reach(grid, point, r.angle, depth);
    r.hit = point + r.reach * Eigen::Vector2d(std::cos(r.angle), std::sin(r.angle));
    open[static_cast<size_t>(i)] = r.reach >= radius;
    open_count += open[static_cast<size_t>(i)] ? 1 : 0;
  }
  if (open_count == 0 || open_count == n) return scan;

  // Walk from a closed ray so no sector is split at the start.
  int start = 0;
  while (open[static_cast<size_t>(start)]) ++start;
  const double ray_deg = 360.0 / n;
  for (int k = 1, run = 0; k <= n; ++k) {
    const int i = (start + k) % n;
    if (open[static_cast<size_t>(i)]) {
      ++run;
      continue;
    }
    if (run == 0) continue;
    const int first = i - run;  // may be negative (wrapped)
    const int count = run;
    run = 0;
    if (count * ray_deg > kOpenSpaceDeg) return scan;
    if (count * ray_deg < options.min_sector_deg) continue;
    Road road;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double longest = 0.0;
    for (int j = 0; j < count; ++j) {
      const Ray& r = rays[static_cast<size_t>(((first + j) % n + n) % n)];
      longest = std::max(longest, r.reach);
      if (r.reach < depth) continue;
      ++road.deep_rays;
      sum += Eigen::Vector2d(std::cos(r.angle), std::sin(r.angle));
    }
    if (road.deep_rays == 0) continue;  // a pocket, not a road
    road.direction_rad = std::atan2(sum.y(), sum.x());
    // O(i-1) and O(i+1): the walls either side of the sector; the closest pair is its narrowest width.
    const auto left = SideColumn(rays, open, first - 1, -1, options.side_points);
    const auto right = SideColumn(rays, open, first + count, +1, options.side_points);
    road.width_m = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& a : left) {
      for (const Eigen::Vector2d& b : right) {
        const double w = (a - b).norm();
        if (w < road.width_m) {
          road.width_m = w;
          road.side_a = a;
          road.side_b = b;
        }
      }
    }
    // The side points are a ray apart, so a door between two rays reads wider than it is; the
    // clearance at the pair's midpoint (the middle of the door) does not.
    const GridCell middle = grid.CellOf(0.5 * (road.side_a + road.side_b));
    if (std::isfinite(road.width_m) && grid.IsFree(middle)) {
      road.width_m = std::min(road.width_m, 2.0 * clearance[grid.Index(middle)] + grid.resolution);
    }
    road.length_m = longest - (0.5 * (road.side_a + road.side_b) - point).norm();
    if (road.width_m < options.min_road_width_m || road.length_m < options.min_road_length_m) continue;
    scan.roads.push_back(road);
  }
  // Two roads closer than θ_th2 are one road an obstacle splits: keep the deeper.
  std::sort(scan.roads.begin(), scan.roads.end(),
            [](const Road& a, const Road& b) { return a.direction_rad < b.direction_rad; });
  for (size_t i = 0; scan.roads.size() > 1 && i < scan.roads.size();) {
    const size_t j = (i + 1) % scan.roads.size();
    if (i != j && IncludedAngle(scan.roads[i].direction_rad, scan.roads[j].direction_rad) <
                      options.theta_th2_deg * kDegree) {
      const size_t drop = scan.roads[i].deep_rays >= scan.roads[j].deep_rays ? j : i;
      scan.roads.erase(scan.roads.begin() + static_cast<long>(drop));
      if (drop < i) --i;
      continue;
    }
    ++i;
  }
  scan.type = TypeOfRoads(scan.roads, options.theta_th1_deg);
  return scan;
}

}  // namespace placegraph::mapping::grid_forks
