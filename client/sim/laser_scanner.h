// The simulated 2D laser: rays cast on the occupancy grid, range noise, and a per-beam
// quality that drops with range and for random bad beams. SimulateRun calls it per keyframe.
#ifndef PLACEGRAPH_CLIENT_SIM_LASER_SCANNER_H_
#define PLACEGRAPH_CLIENT_SIM_LASER_SCANNER_H_

#include <vector>

#include "client/sim/occupancy_grid.h"
#include "client/sim/rng.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct ScanOptions {
  bool enabled = true;              // publish a scan with every keyframe
  double angle_min_deg = -90.0;     // first beam, from the heading (left positive)
  double angle_max_deg = 90.0;      // last beam (included when the increment divides the span)
  double angle_increment_deg = 1.0;
  double range_max_m = 12.0;        // a beam with no wall this close reads range_max_m, quality 0
  double range_noise_m = 0.01;      // std dev of the range error
  double max_quality = 100.0;       // quality of a beam at range 0
  double bad_beam_probability = 0.02;  // chance a beam's quality falls below 10 (the paper's cut)

  // Names the broken rule: increment > 0, angle_min <= angle_max, span <= 360, range > 0,
  // noise >= 0, max_quality >= 10, probability in [0, 1].
  Status Validate() const;
};

struct LaserReadings {
  std::vector<float> ranges_m;
  std::vector<float> qualities;
};

class LaserScanner {
 public:
  // Keeps a reference to `grid`, which must outlive it. Options must be valid.
  LaserScanner(const OccupancyGrid& grid, const ScanOptions& options);

  // The noise-free distance from `position` along world angle `angle` to the first non-free
  // cell (sampled at a tenth of a cell), capped at range_max_m.
  double CastRay(const Eigen::Vector2d& position, double angle) const;

  // One scan from the true pose: beams from angle_min to angle_max relative to `yaw`.
  LaserReadings Scan(const Eigen::Vector2d& position, double yaw, Rng& rng) const;

  int num_beams() const;

 private:
  const OccupancyGrid& grid_;
  ScanOptions options_;
};

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_LASER_SCANNER_H_
