#include "client/sim/loop_closure_detector.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include "client/sim/robot_simulator.h"

namespace placegraph::sim {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

}  // namespace

Status LoopClosureOptions::Validate() const {
  if (!(recall >= 0.0 && recall <= 1.0)) return InvalidArgument("loop closure recall must be in [0, 1]");
  if (!(match_radius_m > 0.0)) return InvalidArgument("match_radius_m must be > 0");
  if (!(max_yaw_difference_deg > 0.0 && max_yaw_difference_deg <= 180.0)) {
    return InvalidArgument("max_yaw_difference_deg must be in (0, 180]");
  }
  if (min_keyframe_gap < 0) return InvalidArgument("min_keyframe_gap must be >= 0");
  if (cooldown_keyframes < 0) return InvalidArgument("cooldown_keyframes must be >= 0");
  if (!(score_min >= 0.0 && score_min <= 1.0)) return InvalidArgument("score_min must be in [0, 1]");
  return Status::Ok();
}

LoopClosureDetector::LoopClosureDetector(const LoopClosureOptions& options) : options_(options) {
  assert(options.Validate().ok());
}

std::optional<LoopClosureDetector::Match> LoopClosureDetector::Observe(size_t robot, uint64_t keyframe_id,
                                                                        uint32_t room_label,
                                                                        const core::Pose& true_pose, Rng& rng) {
  if (counts_.size() <= robot) {
    counts_.resize(robot + 1, 0);
    last_reentry_.resize(robot + 1, 0);
  }
  const uint64_t sequence = counts_[robot]++;
  const Eigen::Vector2d p = true_pose.translation.head<2>();
  const double r = options_.match_radius_m;
  const auto bx = static_cast<int64_t>(std::floor(p.x() / r));
  const auto by = static_cast<int64_t>(std::floor(p.y() / r));

  std::optional<size_t> best;
  double best_d2 = r * r;
  const bool cooling = last_reentry_[robot] != 0 &&
                       sequence + 1 - last_reentry_[robot] <= static_cast<uint64_t>(options_.cooldown_keyframes);
  if (!cooling) {
    for (int64_t y = by - 1; y <= by + 1; ++y) {
      for (int64_t x = bx - 1; x <= bx + 1; ++x) {
        const auto it = buckets_.find(BucketKey(x, y));
        if (it == buckets_.end()) continue;
        for (const size_t i : it->second) {
          const Seen& s = seen_[i];
          if (s.robot == robot && sequence - s.sequence < static_cast<uint64_t>(options_.min_keyframe_gap)) continue;
          if (s.room_label != room_label) continue;
          if (std::abs(AngleDifference(s.pose.yaw(), true_pose.yaw())) > options_.max_yaw_difference_deg * kDegree) {
            continue;
          }
          const double d2 = (s.pose.translation.head<2>() - p).squaredNorm();
          // Nearest wins; on a tie the one seen first, whatever order the buckets are in.
          if (d2 < best_d2 || (d2 == best_d2 && best && i < *best) || (d2 <= best_d2 && !best)) {
            best_d2 = d2;
            best = i;
          }
        }
      }
    }
  }
  buckets_[BucketKey(bx, by)].push_back(seen_.size());
  seen_.push_back({robot, keyframe_id, sequence, room_label, true_pose});
  if (!best) return std::nullopt;
  last_reentry_[robot] = sequence + 1;
  if (!rng.Bernoulli(options_.recall)) return std::nullopt;
  const Seen& s = seen_[*best];
  return Match{s.robot, s.keyframe_id, s.pose};
}

core::Pose RelativePose(const core::Pose& matched, const core::Pose& current) {
  core::Pose out;
  const Eigen::Quaterniond inverse = matched.rotation.conjugate();
  out.rotation = inverse * current.rotation;
  out.translation = inverse * (current.translation - matched.translation);
  return out;
}

}  // namespace placegraph::sim
