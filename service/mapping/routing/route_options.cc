#include "service/mapping/routing/route_options.h"

#include <cmath>
#include <numbers>

namespace placegraph::mapping::routing {

Status RouteOptions::Validate() const {
  auto bad = [](const char* rule) { return InvalidArgument(std::string("route options: ") + rule); };
  if (!(junction_snap_radius_m >= 0) || !std::isfinite(junction_snap_radius_m)) return bad("junction_snap_radius_m must be >= 0");
  if (!(max_snap_distance_m > 0) || !std::isfinite(max_snap_distance_m)) return bad("max_snap_distance_m must be > 0");
  if (!(extent_margin_m >= 0) || !std::isfinite(extent_margin_m)) return bad("extent_margin_m must be >= 0");
  if (!(nominal_speed_mps > 0) || !std::isfinite(nominal_speed_mps)) return bad("nominal_speed_mps must be > 0");
  if (!(turn_threshold_rad > 0) || !(turn_threshold_rad < u_turn_threshold_rad) ||
      !(u_turn_threshold_rad <= std::numbers::pi)) {
    return bad("0 < turn_threshold_rad < u_turn_threshold_rad <= pi");
  }
  if (!(localizability_weight >= 0) || !std::isfinite(localizability_weight)) {
    return bad("localizability_weight (κ) must be >= 0");
  }
  return Status::Ok();
}

}  // namespace placegraph::mapping::routing
