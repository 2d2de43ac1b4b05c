#include "client/replay/scan_occupancy.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace placegraph::replay {
namespace {

// Calls visit(end, hit) for each beam: where it ends, and whether a wall is there.
template <typename Visit>
void ForEachBeam(const core::Scan& scan, const ScanOccupancyOptions& options, Visit visit) {
  const double max_ray_m = options.max_ray_m;
  const Eigen::Vector2d origin = scan.pose.translation.head<2>();
  const double yaw = scan.pose.yaw();
  for (size_t b = 0; b < scan.ranges_m.size(); ++b) {
    const double r = scan.ranges_m[b];
    const bool no_return = r >= scan.range_max_m || !std::isfinite(r);
    if (no_return && !options.trace_no_return) continue;
    const double length = std::min(no_return ? max_ray_m : r, max_ray_m);
    const double angle = yaw + scan.angle_min_rad + static_cast<double>(b) * scan.angle_increment_rad;
    visit(origin, Eigen::Vector2d(origin + length * Eigen::Vector2d(std::cos(angle), std::sin(angle))),
          !no_return && r <= max_ray_m);
  }
}

}  // namespace

Status ScanOccupancyOptions::Validate() const {
  if (!(resolution_m > 0.0)) return InvalidArgument("resolution_m must be > 0");
  if (!(max_ray_m > 0.0)) return InvalidArgument("max_ray_m must be > 0");
  if (!(margin_m > 0.0)) return InvalidArgument("margin_m must be > 0");
  if (!(occupied_ratio > 0.0 && occupied_ratio <= 1.0)) return InvalidArgument("occupied_ratio must be in (0, 1]");
  return Status::Ok();
}

Result<sim::OccupancyGrid> OccupancyFromScans(const std::vector<const core::Scan*>& scans,
                                              const ScanOccupancyOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  if (scans.empty()) return InvalidArgument("no scans to draw");
  Eigen::Vector2d low = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d high = -low;
  for (const core::Scan* scan : scans) {
    ForEachBeam(*scan, options, [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, bool) {
      low = low.cwiseMin(from).cwiseMin(to);
      high = high.cwiseMax(from).cwiseMax(to);
    });
  }
  sim::GridGeometry geometry;
  geometry.resolution = options.resolution_m;
  geometry.origin = low - Eigen::Vector2d::Constant(options.margin_m);
  const Eigen::Vector2d size = (high - low) / options.resolution_m;
  const int margin_cells = static_cast<int>(std::ceil(options.margin_m / options.resolution_m));
  geometry.width = static_cast<int>(std::ceil(size.x())) + 2 * margin_cells + 1;
  geometry.height = static_cast<int>(std::ceil(size.y())) + 2 * margin_cells + 1;

  std::vector<uint32_t> hits(geometry.num_cells(), 0), passes(geometry.num_cells(), 0);
  const double step = 0.5 * options.resolution_m;
  for (const core::Scan* scan : scans) {
    ForEachBeam(*scan, options, [&](const Eigen::Vector2d& from, const Eigen::Vector2d& to, bool hit) {
      const Eigen::Vector2d d = to - from;
      const double length = d.norm();
      const sim::CellIndex end = geometry.WorldToCell(to);
      size_t last = std::numeric_limits<size_t>::max();
      for (double t = 0.0; t < length; t += step) {
        const sim::CellIndex c = geometry.WorldToCell(from + (t / length) * d);
        if (c == end) break;
        const size_t i = geometry.Index(c);
        if (i != last) ++passes[i];
        last = i;
      }
      ++(hit ? hits : passes)[geometry.Index(end)];
    });
  }
  sim::OccupancyGrid grid(geometry, sim::CellState::kUnknown);
  for (size_t i = 0; i < hits.size(); ++i) {
    const double seen = static_cast<double>(hits[i]) + static_cast<double>(passes[i]);
    if (seen == 0.0) continue;
    grid.set(geometry.CellAt(i), static_cast<double>(hits[i]) / seen >= options.occupied_ratio ? sim::CellState::kOccupied
                                                                                               : sim::CellState::kFree);
  }
  return grid;
}

}  // namespace placegraph::replay
