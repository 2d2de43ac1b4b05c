#include "client/sim/junction_pose_sampler.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "client/sim/robot_simulator.h"
#include "client/sim/wall_distance.h"

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

Status JunctionPoseOptions::Validate() const {
  if (!(before_centre_m >= 0.0 && after_centre_m >= 0.0 && lateral_m >= 0.0)) {
    return InvalidArgument("junction poses: before_centre_m, after_centre_m and lateral_m must be >= 0");
  }
  if (!(min_wall_distance_m > 0.0)) return InvalidArgument("junction poses: min_wall_distance_m must be > 0");
  if (!(heading_noise_deg >= 0.0)) return InvalidArgument("junction poses: heading_noise_deg must be >= 0");
  if (!(arrival_tolerance_deg > 0.0 && arrival_tolerance_deg <= 180.0)) {
    return InvalidArgument("junction poses: arrival_tolerance_deg must be in (0, 180]");
  }
  return Status::Ok();
}

JunctionPoseSampler::JunctionPoseSampler(const OccupancyGrid& grid, const RoomLabelImage& labels,
                                         const JunctionTruth& truth, const JunctionPoseOptions& options)
    : grid_(grid), labels_(labels), truth_(truth), options_(options), wall_distance_(WallDistance(grid)) {
  assert(options.Validate().ok());
}

std::optional<JunctionScanPose> JunctionPoseSampler::Sample(const Eigen::Vector2d& near, Rng& rng) const {
  const JunctionProbe probe = truth_.Probe(labels_.LabelAt(near), near);
  if (probe.outlet_directions_rad.empty()) return std::nullopt;
  const size_t k = static_cast<size_t>(rng.UniformInt(0, static_cast<int64_t>(probe.outlet_directions_rad.size()) - 1));
  // Coming in through outlet k: driving opposite to the direction the outlet leads.
  const double travel = probe.outlet_directions_rad[k] + std::numbers::pi;
  const Eigen::Vector2d along(std::cos(travel), std::sin(travel));
  const Eigen::Vector2d side(-along.y(), along.x());
  const double s = rng.Uniform(-options_.before_centre_m, options_.after_centre_m);
  const double l = rng.Uniform(-options_.lateral_m, options_.lateral_m);
  JunctionScanPose pose;
  pose.position = probe.origin + s * along + l * side;
  pose.yaw = travel + options_.heading_noise_deg * kDegree * rng.Normal();
  const std::optional<core::JunctionType> truth = TruthAt(pose.position, travel);
  if (!truth) return std::nullopt;
  pose.truth = *truth;
  return pose;
}

std::optional<core::JunctionType> JunctionPoseSampler::TruthAt(const Eigen::Vector2d& position,
                                                               double travel_yaw) const {
  const CellIndex cell = grid_.WorldToCell(position);
  if (!grid_.IsFree(cell) || wall_distance_[grid_.geometry().Index(cell)] < options_.min_wall_distance_m) {
    return std::nullopt;
  }
  const JunctionProbe here = truth_.Probe(labels_.LabelAt(cell), position);
  if (here.outlet_directions_rad.empty()) return here.type;
  const Eigen::Vector2d along(std::cos(travel_yaw), std::sin(travel_yaw));
  if ((position - here.origin).dot(along) > options_.after_centre_m + grid_.resolution()) return std::nullopt;
  for (const double outlet : here.outlet_directions_rad) {
    if (std::abs(AngleDifference(outlet + std::numbers::pi, travel_yaw)) <= options_.arrival_tolerance_deg * kDegree) {
      return here.type;
    }
  }
  return std::nullopt;
}

}  // namespace placegraph::sim
