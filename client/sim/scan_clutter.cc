#include "client/sim/scan_clutter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

struct Disc {
  Eigen::Vector2d centre;
  double radius;
};

// Distance along unit `d` from `p` to the disc's near side, or infinity.
double HitDistance(const Disc& disc, const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
  const Eigen::Vector2d m = p - disc.centre;
  const double b = m.dot(d);
  const double c = m.squaredNorm() - disc.radius * disc.radius;
  const double disc2 = b * b - c;
  if (disc2 < 0.0) return INFINITY;
  const double t = -b - std::sqrt(disc2);
  return t > 0.0 ? t : INFINITY;
}

}  // namespace

Status ClutterOptions::Validate() const {
  if (!(probability >= 0.0 && probability <= 1.0)) return InvalidArgument("clutter: probability must be in [0, 1]");
  if (max_objects < 0) return InvalidArgument("clutter: max_objects must be >= 0");
  if (!(min_radius_m > 0.0 && min_radius_m <= max_radius_m)) {
    return InvalidArgument("clutter: 0 < min_radius_m <= max_radius_m must hold");
  }
  if (!(min_range_m > 0.0 && min_range_m <= max_range_m)) {
    return InvalidArgument("clutter: 0 < min_range_m <= max_range_m must hold");
  }
  return Status::Ok();
}

void AddClutter(const ClutterOptions& options, const OccupancyGrid& grid, const ScanOptions& scan,
                const Eigen::Vector2d& position, double yaw, LaserReadings& readings, Rng& rng) {
  if (options.max_objects == 0 || !rng.Bernoulli(options.probability)) return;
  const int count = static_cast<int>(rng.UniformInt(1, options.max_objects));
  std::vector<Disc> discs;
  for (int i = 0; i < count; ++i) {
    const double range = rng.Uniform(options.min_range_m, options.max_range_m);
    const double angle = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    const Disc disc{position + range * Eigen::Vector2d(std::cos(angle), std::sin(angle)),
                    rng.Uniform(options.min_radius_m, options.max_radius_m)};
    if (grid.IsFree(grid.WorldToCell(disc.centre)) && range > disc.radius + 0.2) discs.push_back(disc);
  }
  for (size_t i = 0; i < readings.ranges_m.size(); ++i) {
    const double angle = yaw + (scan.angle_min_deg + static_cast<double>(i) * scan.angle_increment_deg) * kDegree;
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    double nearest = INFINITY;
    for (const Disc& disc : discs) nearest = std::min(nearest, HitDistance(disc, position, d));
    if (nearest < readings.ranges_m[i] && nearest < scan.range_max_m) {
      readings.ranges_m[i] = static_cast<float>(nearest);
      if (!readings.qualities.empty()) {
        const double fraction = nearest / scan.range_max_m;
        readings.qualities[i] = static_cast<float>(scan.max_quality * (1.0 - fraction * fraction));
      }
    }
  }
}

}  // namespace placegraph::sim
