#include "client/sim/scanner_models.h"

#include <algorithm>
#include <numbers>
#include <utility>

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

Status DropoutOptions::Validate() const {
  if (!(run_start_probability >= 0.0 && run_start_probability <= 1.0)) {
    return InvalidArgument("dropouts: run_start_probability must be in [0, 1]");
  }
  if (!(isolated_probability >= 0.0 && isolated_probability <= 1.0)) {
    return InvalidArgument("dropouts: isolated_probability must be in [0, 1]");
  }
  if (max_run_beams < 1) return InvalidArgument("dropouts: max_run_beams must be >= 1");
  if (!(missing_range_m >= 0.f)) return InvalidArgument("dropouts: missing_range_m must be >= 0");
  return Status::Ok();
}

ScannerModel Sick180() {
  ScannerModel m;
  m.name = "sick-180";
  m.scan.angle_min_deg = -90.0;
  m.scan.angle_max_deg = 90.0;
  m.scan.angle_increment_deg = 1.0;
  m.scan.range_max_m = 12.0;
  m.scan.range_noise_m = 0.01;
  return m;
}

ScannerModel Urg270() {
  ScannerModel m;
  m.name = "urg-270";
  m.scan.angle_min_deg = -135.0;
  m.scan.angle_max_deg = 135.0;
  m.scan.angle_increment_deg = 270.0 / 725.0;
  m.scan.range_max_m = 5.6;
  m.scan.range_noise_m = 0.02;
  m.scan.bad_beam_probability = 0.0;  // no qualities: weak returns show as missing readings instead
  m.dropouts.run_start_probability = 0.01;
  m.dropouts.max_run_beams = 15;
  m.dropouts.isolated_probability = 0.03;
  m.dropouts.missing_range_m = 0.f;
  m.dropouts.reports_qualities = false;
  return m;
}

ScannerModel Lidar360() {
  ScannerModel m;
  m.name = "lidar-360";
  m.scan.angle_min_deg = -180.0;
  m.scan.angle_max_deg = 179.5;
  m.scan.angle_increment_deg = 0.5;
  m.scan.range_max_m = 12.0;
  m.scan.range_noise_m = 0.02;
  m.scan.bad_beam_probability = 0.05;
  return m;
}

std::vector<ScannerModel> StandardScannerModels() { return {Sick180(), Urg270(), Lidar360()}; }

void ApplyDropouts(const DropoutOptions& options, double range_max_m, LaserReadings& readings, Rng& rng) {
  const size_t n = readings.ranges_m.size();
  const float no_return = static_cast<float>(range_max_m);  // as LaserScanner writes it
  int run_left = 0;
  for (size_t i = 0; i < n; ++i) {
    const bool has_return = readings.ranges_m[i] < no_return;
    if (!has_return) {
      run_left = 0;  // a run is one surface; open space ends it
      continue;
    }
    if (run_left == 0 && rng.Bernoulli(options.run_start_probability)) {
      run_left = static_cast<int>(rng.UniformInt(1, options.max_run_beams));
    }
    if (run_left > 0 || rng.Bernoulli(options.isolated_probability)) {
      readings.ranges_m[i] = options.missing_range_m;
      if (!readings.qualities.empty()) readings.qualities[i] = 0.f;
    }
    run_left = std::max(0, run_left - 1);
  }
  if (!options.reports_qualities) readings.qualities.clear();
}

core::Scan ToCoreScan(const ScannerModel& model, LaserReadings readings) {
  core::Scan scan;
  scan.angle_min_rad = static_cast<float>(model.scan.angle_min_deg * kDegree);
  scan.angle_increment_rad = static_cast<float>(model.scan.angle_increment_deg * kDegree);
  scan.range_max_m = static_cast<float>(model.scan.range_max_m);
  scan.ranges_m = std::move(readings.ranges_m);
  scan.qualities = std::move(readings.qualities);
  return scan;
}

}  // namespace placegraph::sim
