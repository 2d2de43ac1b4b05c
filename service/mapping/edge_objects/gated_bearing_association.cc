#include "service/mapping/edge_objects/gated_bearing_association.h"

#include <cmath>

namespace placegraph::mapping::edge_objects {
namespace {

constexpr double kDegree = M_PI / 180;

double AngleBetween(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

}  // namespace

std::optional<double> GatedBearingAssociation::Cost(const TrackHead& track, const KeyframeMotion& motion,
                                                    const SeenDetection& detection) const {
  // Two rays 0.5 m apart place an object poorly: its prediction is trusted from the third on.
  if (track.position && track.detections >= 3) {
    const Eigen::Vector2d to = *track.position - motion.position;
    if (to.norm() > options_.max_range_m) return std::nullopt;
    const double off = AngleBetween(detection.ray.direction_rad, std::atan2(to.y(), to.x()));
    if (off > options_.gate_bearing_deg * kDegree) return std::nullopt;
    return off;
  }
  const double turned = AngleBetween(detection.ray.direction_rad, track.last.ray.direction_rad);
  if (turned > options_.first_gate_bearing_deg * kDegree) return std::nullopt;
  // Rays that already meet must meet in front of both cameras and within range.
  if (std::optional<Eigen::Vector2d> o = TriangulateBearings(track.last.ray, detection.ray, 0.5 * kDegree)) {
    if ((*o - motion.position).norm() > options_.max_range_m) return std::nullopt;
  } else if (turned > 0.5 * kDegree) {
    return std::nullopt;  // they diverge: not one object
  }
  // Twice the cost of a predicted pair: a triangulated track's evidence is stronger.
  return 2 * turned;
}

std::vector<std::pair<size_t, size_t>> GatedBearingAssociation::Associate(
    const std::vector<TrackHead>& tracks, const std::vector<KeyframeMotion>& motions,
    const std::vector<SeenDetection>& detections) const {
  return GreedyPairs(tracks.size(), detections.size(),
                     [&](size_t t, size_t d) { return Cost(tracks[t], motions[t], detections[d]); });
}

}  // namespace placegraph::mapping::edge_objects
