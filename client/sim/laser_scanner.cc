#include "client/sim/laser_scanner.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kQualityCut = 10.0;  // the laser paper keeps readings with quality >= 10
constexpr double kQualityJitter = 0.05;

}  // namespace

Status ScanOptions::Validate() const {
  if (!(angle_increment_deg > 0.0)) return InvalidArgument("angle_increment_deg must be > 0");
  if (!(angle_min_deg <= angle_max_deg)) return InvalidArgument("angle_min_deg must be <= angle_max_deg");
  if (!(angle_max_deg - angle_min_deg <= 360.0)) return InvalidArgument("scan span must be <= 360 degrees");
  if (!(range_max_m > 0.0)) return InvalidArgument("scan range_max_m must be > 0");
  if (!(range_noise_m >= 0.0)) return InvalidArgument("range_noise_m must be >= 0");
  if (!(max_quality >= kQualityCut)) return InvalidArgument("max_quality must be >= 10");
  if (!(bad_beam_probability >= 0.0 && bad_beam_probability <= 1.0)) {
    return InvalidArgument("bad_beam_probability must be in [0, 1]");
  }
  return Status::Ok();
}

LaserScanner::LaserScanner(const OccupancyGrid& grid, const ScanOptions& options) : grid_(grid), options_(options) {
  assert(options.Validate().ok());
}

int LaserScanner::num_beams() const {
  return static_cast<int>(std::floor((options_.angle_max_deg - options_.angle_min_deg) / options_.angle_increment_deg +
                                     1e-9)) +
         1;
}

double LaserScanner::CastRay(const Eigen::Vector2d& position, double angle) const {
  // Amanatides-Woo traversal: visit every cell the ray crosses, in order, exactly.
  const double max_range = options_.range_max_m;
  const double res = grid_.resolution();
  const Eigen::Vector2d local = (position - grid_.origin()) / res;  // in cells
  const double dx = std::cos(angle), dy = std::sin(angle);
  CellIndex cell{static_cast<int>(std::floor(local.x())), static_cast<int>(std::floor(local.y()))};
  if (!grid_.Contains(cell)) return max_range;
  if (!grid_.IsFree(cell)) return 0.0;
  const int step_x = dx > 0 ? 1 : -1;
  const int step_y = dy > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double delta_x = dx != 0.0 ? std::abs(1.0 / dx) : kInf;
  const double delta_y = dy != 0.0 ? std::abs(1.0 / dy) : kInf;
  double next_x = dx != 0.0 ? ((dx > 0 ? cell.x + 1 - local.x() : local.x() - cell.x) * delta_x) : kInf;
  double next_y = dy != 0.0 ? ((dy > 0 ? cell.y + 1 - local.y() : local.y() - cell.y) * delta_y) : kInf;
  const double max_cells = max_range / res;
  while (true) {
    double t;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      cell.x += step_x;
    } else {
      t = next_y;
      next_y += delta_y;
      cell.y += step_y;
    }
    if (t >= max_cells) return max_range;
    // Outside the grid nothing reflects: the beam reads as no return.
    if (!grid_.Contains(cell)) return max_range;
    if (grid_.at(cell) != CellState::kFree) return t * res;
  }
}

LaserReadings LaserScanner::Scan(const Eigen::Vector2d& position, double yaw, Rng& rng) const {
  const int n = num_beams();
  LaserReadings out;
  out.ranges_m.reserve(static_cast<size_t>(n));
  out.qualities.reserve(static_cast<size_t>(n));
  const double max_range = options_.range_max_m;
  for (int i = 0; i < n; ++i) {
    const double angle = yaw + (options_.angle_min_deg + i * options_.angle_increment_deg) * kDegree;
    const double truth = CastRay(position, angle);
    if (truth >= max_range) {
      out.ranges_m.push_back(static_cast<float>(max_range));
      out.qualities.push_back(0.f);
      continue;
    }
    const double range = std::clamp(truth + options_.range_noise_m * rng.Normal(), 0.0, max_range);
    const double fraction = range / max_range;
    // Returns weaken with range; some beams (glass, dark surfaces) come back poor anyway.
    double quality = options_.max_quality * (1.0 - fraction * fraction) * (1.0 + kQualityJitter * rng.Normal());
    if (rng.Bernoulli(options_.bad_beam_probability)) quality = rng.Uniform(0.0, kQualityCut);
    out.ranges_m.push_back(static_cast<float>(range));
    out.qualities.push_back(static_cast<float>(std::clamp(quality, 0.0, options_.max_quality)));
  }
  return out;
}

}  // namespace placegraph::sim
