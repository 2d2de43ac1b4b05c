#include "client/sim/slam_error_model.h"

#include <cassert>
#include <cmath>
#include <numbers>

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

bool IsProbability(double p) { return p >= 0.0 && p <= 1.0; }

}  // namespace

Status SlamErrorOptions::Validate() const {
  for (const auto& [value, name] :
       {std::pair{drift_xy_m_per_sqrt_m, "drift_xy_m_per_sqrt_m"}, std::pair{drift_yaw_deg_per_sqrt_m, "drift_yaw_deg_per_sqrt_m"},
        std::pair{noise_xy_m, "noise_xy_m"}, std::pair{noise_yaw_deg, "noise_yaw_deg"},
        std::pair{lost_min_distance_m, "lost_min_distance_m"}}) {
    if (!(value >= 0.0)) return InvalidArgument(std::string(name) + " must be >= 0");
  }
  for (const auto& [value, name] : {std::pair{landmark_dropout, "landmark_dropout"},
                                    std::pair{descriptor_bit_flip, "descriptor_bit_flip"},
                                    std::pair{lost_probability, "lost_probability"}}) {
    if (!IsProbability(value)) return InvalidArgument(std::string(name) + " must be in [0, 1]");
  }
  if (!(lost_max_distance_m >= lost_min_distance_m)) {
    return InvalidArgument("lost_max_distance_m must be >= lost_min_distance_m");
  }
  return Status::Ok();
}

PoseErrorModel::PoseErrorModel(const SlamErrorOptions& options, Rng rng) : options_(options), rng_(rng) {
  assert(options.Validate().ok());
}

core::Pose PoseErrorModel::Estimate(const core::Pose& true_pose, double driven_m) {
  // A random walk per metre driven: its variance grows linearly with distance.
  const double walk = std::sqrt(std::max(driven_m, 0.0));
  drift_x_ += options_.drift_xy_m_per_sqrt_m * walk * rng_.Normal();
  drift_y_ += options_.drift_xy_m_per_sqrt_m * walk * rng_.Normal();
  drift_yaw_ += options_.drift_yaw_deg_per_sqrt_m * kDegree * walk * rng_.Normal();
  const double x = true_pose.translation.x() + drift_x_ + options_.noise_xy_m * rng_.Normal();
  const double y = true_pose.translation.y() + drift_y_ + options_.noise_xy_m * rng_.Normal();
  const double yaw = true_pose.yaw() + drift_yaw_ + options_.noise_yaw_deg * kDegree * rng_.Normal();
  return core::Pose::Planar(x, y, yaw);
}

void PoseErrorModel::Reset() {
  drift_x_ = drift_y_ = drift_yaw_ = 0.0;
}

std::vector<uint64_t> DropLandmarks(const std::vector<uint64_t>& ids, double dropout, Rng& rng) {
  if (dropout <= 0.0) return ids;
  std::vector<uint64_t> kept;
  kept.reserve(ids.size());
  for (const uint64_t id : ids) {
    if (!rng.Bernoulli(dropout)) kept.push_back(id);
  }
  return kept;
}

void FlipDescriptorBits(std::vector<uint8_t>& descriptors, double p, Rng& rng) {
  if (p <= 0.0) return;
  for (uint8_t& byte : descriptors) {
    for (int bit = 0; bit < 8; ++bit) {
      if (rng.Bernoulli(p)) byte = static_cast<uint8_t>(byte ^ (1u << bit));
    }
  }
}

}  // namespace placegraph::sim
