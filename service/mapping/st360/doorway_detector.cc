#include "service/mapping/st360/doorway_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace placegraph::mapping::st360 {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();
constexpr double kMinStepM = 0.05;  // shorter steps (turning on the spot) cross nothing

// One side of a gap is open past it. Obstacles on that side's jamb line (at `jamb_side` along
// `across` from `centre`), beyond the band, spanning corridor_wall_m along the path: the corridor's
// wall comes back after a side opening; a room's wall flush with a corner door does not.
bool CorridorGoesOn(const ScanPoints& scan, const Eigen::Vector2d& centre, const Eigen::Vector2d& normal,
                    const Eigen::Vector2d& across, double jamb_side, const DoorwayOptions& options) {
  double nearest = kNone, farthest = -kNone;
  for (const Eigen::Vector2d& p : scan.points) {
    const Eigen::Vector2d d = p - centre;
    const double forward = d.dot(normal);
    if (forward <= options.open_to_m || forward > options.corridor_resume_m) continue;
    if (std::abs(d.dot(across) - jamb_side) > options.corridor_line_m) continue;
    nearest = std::min(nearest, forward);
    farthest = std::max(farthest, forward);
  }
  return farthest - nearest >= options.corridor_wall_m;
}

}  // namespace

Status DoorwayOptions::Validate() const {
  if (!(max_width_m > 0.0)) return InvalidArgument("max_width_m must be > 0");
  if (!(open_from_m > 0.0) || !(open_from_m <= open_to_m)) {
    return InvalidArgument("open_from_m must be > 0 and <= open_to_m");
  }
  if (!(open_margin_m >= 0.0)) return InvalidArgument("open_margin_m must be >= 0");
  if (!(jamb_inset_m >= 0.0)) return InvalidArgument("jamb_inset_m must be >= 0");
  if (!(corridor_resume_m == 0.0 || corridor_resume_m > open_to_m)) {
    return InvalidArgument("corridor_resume_m must be 0 or > open_to_m");
  }
  if (!(corridor_line_m >= 0.0) || !(corridor_wall_m >= 0.0)) {
    return InvalidArgument("corridor_line_m and corridor_wall_m must be >= 0");
  }
  if (!(slack_m >= 0.0)) return InvalidArgument("slack_m must be >= 0");
  if (separating_crossings < 0) return InvalidArgument("separating_crossings must be >= 0");
  if (settle_keyframes < 1) return InvalidArgument("settle_keyframes must be >= 1");
  if (lookback_keyframes < 1) return InvalidArgument("lookback_keyframes must be >= 1");
  if (!(same_doorway_m >= 0.0)) return InvalidArgument("same_doorway_m must be >= 0");
  if (excursion_min_keyframes < 1 || excursion_max_keyframes < excursion_min_keyframes) {
    return InvalidArgument("excursion_min_keyframes must be >= 1 and <= excursion_max_keyframes");
  }
  if (!(change_threshold >= 0.0 && change_threshold <= 1.0)) {
    return InvalidArgument("change_threshold must be in [0, 1]");
  }
  return Status::Ok();
}

const options::OptionTable<DoorwayOptions>& DoorwayOptionTable() {
  using O = DoorwayOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("enabled", &O::enabled, "read doorways from laser scans (departure 11); false: ignore scans"),
      Field("max_width_m", &O::max_width_m, "a doorway is a gap between two obstacles at most this wide"),
      Field("open_from_m", &O::open_from_m, "start of the band past the gap (along its normal) that must be clear"),
      Field("open_to_m", &O::open_to_m, "end of that band"),
      Field("open_margin_m", &O::open_margin_m, "clearance on each side of the gap past it"),
      Field("corner_doors", &O::corner_doors, "a door may open on one side only (in a room's corner)"),
      Field("jamb_inset_m", &O::jamb_inset_m, "corner doors: obstacles this far inside the jambs count"),
      Field("corridor_resume_m", &O::corridor_resume_m, "a wall coming back up to here means a corridor; 0: off"),
      Field("corridor_line_m", &O::corridor_line_m, "obstacles this close to the open jamb's line are its wall"),
      Field("corridor_wall_m", &O::corridor_wall_m, "a wall spanning this far along the path goes on"),
      Field("slack_m", &O::slack_m, "the gap may lie this far before or after the step"),
      Field("separating_crossings", &O::separating_crossings,
            "places changed between through a doorway this often never merge; 0: off"),
      Field("settle_keyframes", &O::settle_keyframes, "a passage ends this many keyframes after its last step"),
      Field("lookback_keyframes", &O::lookback_keyframes, "a passage starts this many keyframes before its first"),
      Field("same_doorway_m", &O::same_doorway_m, "steps' midpoints this close are one doorway"),
      Field("excursions", &O::excursions, "an in-and-out through one doorway that changed no place makes one"),
      Field("excursion_min_keyframes", &O::excursion_min_keyframes, "fewest keyframes of such an excursion"),
      Field("excursion_max_keyframes", &O::excursion_max_keyframes, "most keyframes of such an excursion"),
      Field("change_threshold", &O::change_threshold,
            "a doorway step changes place above this P_change; 1: only change.change_threshold"),
  };
  return table;
}

ScanPoints ToScanPoints(const core::Scan& scan) {
  ScanPoints result;
  result.origin = scan.pose.translation.head<2>();
  const double yaw = scan.pose.yaw();
  result.points.reserve(scan.ranges_m.size());
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r <= 0.0 || r >= scan.range_max_m) continue;
    const double a = yaw + scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    result.points.emplace_back(result.origin + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return result;
}

bool CrossesDoorway(const ScanPoints& scan, const Eigen::Vector2d& to, const DoorwayOptions& options) {
  Eigen::Vector2d along = to - scan.origin;
  const double step = along.norm();
  if (step < kMinStepM) return false;
  along /= step;
  const Eigen::Vector2d left(-along.y(), along.x());
  // Jamb candidates: obstacles beside the step (slack before and after it included).
  const double reach = options.max_width_m;
  std::vector<Eigen::Vector2d> lefts, rights;
  for (const Eigen::Vector2d& p : scan.points) {
    const Eigen::Vector2d d = p - scan.origin;
    const double s = d.dot(along);
    const double t = d.dot(left);
    if (s < -options.slack_m - reach || s > step + options.slack_m + reach || std::abs(t) > reach) continue;
    (t > 0.0 ? lefts : rights).push_back(p);
  }
  // The narrowest gap between a left and a right obstacle that the step passes through.
  double best = kNone;
  Eigen::Vector2d best_a = Eigen::Vector2d::Zero(), best_b = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& a : lefts) {
    for (const Eigen::Vector2d& b : rights) {
      const double width = (a - b).norm();
      if (width > options.max_width_m || width >= best) continue;
      // a lies left of the step's line and b right of it, so the line crosses ab; where, along the step?
      const Eigen::Vector2d ab = b - a;
      const double denom = along.x() * ab.y() - along.y() * ab.x();
      if (std::abs(denom) < 1e-9) continue;
      const Eigen::Vector2d ao = a - scan.origin;
      const double s = (ao.x() * ab.y() - ao.y() * ab.x()) / denom;  // along the step
      if (s < -options.slack_m || s > step + options.slack_m) continue;
      best = width;
      best_a = a;
      best_b = b;
    }
  }
  if (best == kNone) return false;
  // Past the gap (along its normal, the way the robot goes) the band it opens into is clear of
  // obstacles beyond the jambs' own width plus a margin: a doorway opens, a narrow corridor goes on.
  const Eigen::Vector2d centre = 0.5 * (best_a + best_b);
  const Eigen::Vector2d across = (best_a - best_b) / best;
  Eigen::Vector2d normal(-across.y(), across.x());
  if (normal.dot(along) < 0.0) normal = -normal;
  const double half_band = 0.5 * best + options.open_margin_m;
  // Without corner doors every obstacle in the band blocks; with them, only walls on both sides.
  const double inner = options.corner_doors ? 0.5 * best - options.jamb_inset_m : 0.0;
  bool blocked_a = false, blocked_b = false;
  for (const Eigen::Vector2d& p : scan.points) {
    const Eigen::Vector2d d = p - centre;
    const double forward = d.dot(normal);
    if (forward < options.open_from_m || forward > options.open_to_m) continue;
    const double side = d.dot(across);
    if (std::abs(side) >= half_band) continue;
    if (!options.corner_doors) return false;
    if (side >= inner) blocked_a = true;
    if (side <= -inner) blocked_b = true;
    if (blocked_a && blocked_b) return false;
  }
  if (blocked_a == blocked_b || options.corridor_resume_m <= 0.0) return true;
  return !CorridorGoesOn(scan, centre, normal, across, blocked_a ? -0.5 * best : 0.5 * best, options);
}

}  // namespace placegraph::mapping::st360
