#include "service/mapping/edge_objects/edge_object_options.h"

#include <string>
#include <utility>

namespace placegraph::mapping::edge_objects {

Status EdgeObjectOptions::Validate() const {
  const auto broken = [](const std::string& rule) { return InvalidArgument("edge objects: " + rule); };
  if (!(alpha_deg > 0 && alpha_deg < 180)) return broken("alpha_deg must be in (0, 180)");
  if (!(min_confidence >= 0 && min_confidence <= 1)) return broken("min_confidence must be in [0, 1]");
  if (max_gap_keyframes < 1) return broken("max_gap_keyframes must be >= 1");
  for (const auto& [value, name] :
       {std::pair{max_turn_deg, "max_turn_deg"}, std::pair{gate_bearing_deg, "gate_bearing_deg"},
        std::pair{first_gate_bearing_deg, "first_gate_bearing_deg"}, std::pair{min_ray_angle_deg, "min_ray_angle_deg"},
        std::pair{max_range_m, "max_range_m"}, std::pair{max_lateral_m, "max_lateral_m"},
        std::pair{edge_margin_m, "edge_margin_m"}, std::pair{merge_radius_m, "merge_radius_m"}}) {
    if (!(value > 0)) return broken(std::string(name) + " must be > 0");
  }
  if (min_detections < 2) return broken("min_detections must be >= 2 (two bearings make a position)");
  if (max_missed_passes < 1) return broken("max_missed_passes must be >= 1");
  return Status::Ok();
}

}  // namespace placegraph::mapping::edge_objects
