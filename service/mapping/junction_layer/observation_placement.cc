#include "service/mapping/junction_layer/observation_placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace placegraph::mapping::junction_layer {
namespace {

constexpr double kMinRangeM = 0.05;  // shorter readings are scanners' error codes

}  // namespace

Status ObservationPlacementOptions::Validate() const {
  if (!(lookahead_m >= 0.0)) return InvalidArgument("lookahead_m must be >= 0");
  if (!(wall_margin_m >= 0.0)) return InvalidArgument("wall_margin_m must be >= 0");
  if (!(ahead_sector_deg > 0.0 && ahead_sector_deg <= 90.0)) return InvalidArgument("ahead_sector_deg must be in (0, 90]");
  return Status::Ok();
}

const options::OptionTable<ObservationPlacementOptions>& ObservationPlacementOptionTable() {
  using O = ObservationPlacementOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("lookahead_m", &O::lookahead_m,
            "an observation lies this far ahead of the scan pose (the classifier reads a junction while arriving)"),
      Field("wall_margin_m", &O::wall_margin_m, "... but at least this far short of the nearest return straight ahead"),
      Field("ahead_sector_deg", &O::ahead_sector_deg, "straight ahead: beams within this of the heading"),
  };
  return table;
}

Eigen::Vector2d PlaceObservation(const core::Scan& scan, const Eigen::Vector2d& position, double yaw,
                                 const ObservationPlacementOptions& options) {
  double ahead = options.lookahead_m + options.wall_margin_m;
  const double sector = options.ahead_sector_deg * std::numbers::pi / 180.0;
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = std::remainder(scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad,
                                    2.0 * std::numbers::pi);
    const float r = scan.ranges_m[i];
    if (std::abs(a) > sector || !std::isfinite(r) || r < kMinRangeM || r >= scan.range_max_m) continue;
    ahead = std::min(ahead, static_cast<double>(r));
  }
  const double shift = std::clamp(ahead - options.wall_margin_m, 0.0, options.lookahead_m);
  return position + shift * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
}

}  // namespace placegraph::mapping::junction_layer
