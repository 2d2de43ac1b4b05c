// Pairs one keyframe's detections of a class with the tracks of that class (§3.2: tracking per
// category between consecutive captures). The object tracker holds one; two rules implement it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TRACK_ASSOCIATION_INTERFACE_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TRACK_ASSOCIATION_INTERFACE_H_

#include <cstddef>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/mapping/edge_objects/bearing_triangulation.h"

namespace placegraph::mapping::edge_objects {

// A detection as the tracker sees it: its box and the map-frame ray it was seen along.
struct SeenDetection {
  core::Detection detection;
  double bearing_rad = 0;  // β, from bearing_rad or from the box and α
  CameraRay ray;
};

// What association knows of an open track: its newest detection, the box displacement that led
// to it (r7, r8; zero for a track of one detection) and where it triangulates so far.
struct TrackHead {
  SeenDetection last;
  Eigen::Vector2d last_pose_position = Eigen::Vector2d::Zero();
  double last_pose_yaw = 0;
  Eigen::Vector2d displacement_px = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> position;  // none until its rays meet
  int detections = 0;
};

// The robot's motion from the keyframe of a track's last detection to the new keyframe.
struct KeyframeMotion {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the new keyframe's
  double yaw = 0;
  double distance_m = 0;   // r1 (in metres here)
  double rotation_rad = 0; // r2, signed
};

class TrackAssociationInterface {
 public:
  virtual ~TrackAssociationInterface() = default;
  // Pairs (track index, detection index), each index at most once; tracks and detections are
  // of one class, `motions[i]` is track i's motion to the new keyframe. Any thread, const.
  virtual std::vector<std::pair<size_t, size_t>> Associate(const std::vector<TrackHead>& tracks,
                                                           const std::vector<KeyframeMotion>& motions,
                                                           const std::vector<SeenDetection>& detections) const = 0;
};

// Picks pairs by ascending cost, each track and detection once: `cost` returns none for a pair
// outside the gate. Both rules use it.
std::vector<std::pair<size_t, size_t>> GreedyPairs(size_t tracks, size_t detections,
                                                   const std::function<std::optional<double>(size_t, size_t)>& cost);

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_TRACK_ASSOCIATION_INTERFACE_H_
