#include "service/mapping/edge_objects/object_tracker.h"

#include <cassert>
#include <cmath>
#include <map>

#include "service/mapping/edge_objects/tracking_vector.h"

namespace placegraph::mapping::edge_objects {
namespace {

constexpr double kDegree = M_PI / 180;

}  // namespace

ObjectTracker::ObjectTracker(const EdgeObjectOptions& options, const TrackAssociationInterface* association)
    : options_(options), association_(association) {
  assert(options_.Validate().ok());
}

void ObjectTracker::Extend(Track& track, const SeenDetection& seen, uint64_t keyframe_id, size_t index,
                           const Eigen::Vector2d& position, double yaw, const Eigen::Vector2d& displacement_px) {
  track.head.last = seen;
  track.head.last_pose_position = position;
  track.head.last_pose_yaw = yaw;
  track.head.displacement_px = displacement_px;
  ++track.head.detections;
  track.rays.push_back(seen.ray);
  track.head.position = IntersectRays(track.rays, options_.min_ray_angle_deg * kDegree);
  track.observer_sum += position;
  track.heading_sum += Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  track.members.emplace_back(keyframe_id, index);
  track.last_frame = frame_;
}

TrackedObject ObjectTracker::Ended(const Track& track) const {
  TrackedObject object;
  object.class_id = track.head.last.detection.class_id;
  const double n = static_cast<double>(track.members.size());
  object.observer_position = track.observer_sum / n;
  if (track.heading_sum.norm() > 0) object.travel_direction = track.heading_sum.normalized();
  object.members = track.members;
  object.first_keyframe = track.members.front().first;
  object.last_keyframe = track.members.back().first;
  if (static_cast<int>(track.members.size()) >= options_.min_detections && track.head.position &&
      (*track.head.position - object.observer_position).norm() <= options_.max_range_m) {
    object.position = track.head.position;
  }
  return object;
}

std::vector<TrackedObject> ObjectTracker::AddKeyframe(uint64_t keyframe_id, const Eigen::Vector2d& position,
                                                      double yaw, const std::vector<core::Detection>& detections) {
  ++frame_;
  std::vector<TrackedObject> ended;
  for (auto it = open_.begin(); it != open_.end();) {
    if (frame_ - it->last_frame > static_cast<uint64_t>(options_.max_gap_keyframes)) {
      ended.push_back(Ended(*it));
      it = open_.erase(it);
    } else {
      ++it;
    }
  }
  // Per class (§3.2: tracking is applied independently for each category).
  std::map<uint16_t, std::vector<size_t>> by_class;
  std::vector<SeenDetection> seen(detections.size());
  for (size_t i = 0; i < detections.size(); ++i) {
    const core::Detection& d = detections[i];
    if (d.confidence < options_.min_confidence) continue;
    const double bearing = options_.bearing_from_image ? BearingFromImageX(d.bbox_cx, options_.alpha_deg * kDegree)
                                                       : d.bearing_rad;
    seen[i] = {d, bearing, RayOf(position, yaw, bearing)};
    by_class[d.class_id].push_back(i);
  }
  for (const auto& [class_id, indices] : by_class) {
    std::vector<size_t> track_of;  // candidate track -> index into open_
    std::vector<TrackHead> heads;
    std::vector<KeyframeMotion> motions;
    for (size_t t = 0; t < open_.size(); ++t) {
      const Track& track = open_[t];
      if (track.head.last.detection.class_id != class_id || track.last_frame == frame_) continue;
      const double rotation = std::remainder(yaw - track.head.last_pose_yaw, 2 * M_PI);
      if (std::abs(rotation) > options_.max_turn_deg * kDegree) continue;  // r2: not straight motion
      track_of.push_back(t);
      heads.push_back(track.head);
      motions.push_back({position, yaw, (position - track.head.last_pose_position).norm(), rotation});
    }
    std::vector<SeenDetection> candidates;
    for (size_t i : indices) candidates.push_back(seen[i]);
    std::vector<bool> taken(indices.size());
    for (const auto& [t, d] : association_->Associate(heads, motions, candidates)) {
      Track& track = open_[track_of[t]];
      const Eigen::Vector2d step = CentroidDisplacementPx(track.head.last.detection, candidates[d].detection);
      Extend(track, candidates[d], keyframe_id, indices[d], position, yaw, step);
      taken[d] = true;
    }
    for (size_t d = 0; d < indices.size(); ++d) {
      if (taken[d]) continue;
      Track track;
      Extend(track, candidates[d], keyframe_id, indices[d], position, yaw, Eigen::Vector2d::Zero());
      open_.push_back(std::move(track));
    }
  }
  return ended;
}

std::vector<TrackedObject> ObjectTracker::Finish() {
  std::vector<TrackedObject> ended;
  for (const Track& track : open_) ended.push_back(Ended(track));
  open_.clear();
  return ended;
}

std::optional<uint64_t> ObjectTracker::oldest_open_keyframe() const {
  std::optional<uint64_t> oldest;
  for (const Track& track : open_) {
    const uint64_t first = track.members.front().first;
    if (!oldest || first < *oldest) oldest = first;
  }
  return oldest;
}

}  // namespace placegraph::mapping::edge_objects
