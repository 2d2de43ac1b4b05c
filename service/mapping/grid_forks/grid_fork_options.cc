#include "service/mapping/grid_forks/grid_fork_options.h"

namespace placegraph::mapping::grid_forks {
namespace {

bool InOpenAngle(double deg) { return deg > 0.0 && deg < 180.0; }

}  // namespace

Status GridForkOptions::Validate() const {
  if (!(candidate_spacing_m > 0.0)) return InvalidArgument("candidate_spacing_m must be > 0");
  if (!(skeleton_angle_deg >= 0.0 && skeleton_angle_deg <= 180.0)) {
    return InvalidArgument("skeleton_angle_deg must be in [0, 180]");
  }
  if (num_rays < 8) return InvalidArgument("num_rays must be >= 8");
  if (!(scan_radius_m > 0.0)) return InvalidArgument("scan_radius_m (R) must be > 0");
  if (!(scan_width_factor > 0.0)) return InvalidArgument("scan_width_factor (k_R) must be > 0");
  if (!(road_depth_factor >= 1.0)) return InvalidArgument("road_depth_factor (k_D) must be >= 1");
  if (!InOpenAngle(min_sector_deg)) return InvalidArgument("min_sector_deg must be in (0, 180)");
  if (!(min_road_width_m > 0.0)) return InvalidArgument("min_road_width_m (w_min) must be > 0");
  if (!(min_road_length_m > 0.0)) return InvalidArgument("min_road_length_m (l_min) must be > 0");
  if (!InOpenAngle(theta_th1_deg)) return InvalidArgument("theta_th1_deg must be in (0, 180)");
  if (!InOpenAngle(theta_th2_deg)) return InvalidArgument("theta_th2_deg must be in (0, 180)");
  if (side_points < 1) return InvalidArgument("side_points must be >= 1");
  if (!(corridor_max_width_m > 0.0)) return InvalidArgument("corridor_max_width_m must be > 0");
  if (!(corridor_min_aspect >= 0.0)) return InvalidArgument("corridor_min_aspect must be >= 0");
  if (!(merge_radius_m > 0.0)) return InvalidArgument("merge_radius_m must be > 0");
  if (min_candidates < 1) return InvalidArgument("min_candidates must be >= 1");
  if (!(max_shift_m > 0.0)) return InvalidArgument("max_shift_m must be > 0");
  return Status::Ok();
}

}  // namespace placegraph::mapping::grid_forks
