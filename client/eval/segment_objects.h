// The objects a robot places along one travelled segment, from its keyframes' SLAM poses and
// detections. The localization sequences call an estimator; the interim one is below.
#ifndef PLACEGRAPH_CLIENT_EVAL_SEGMENT_OBJECTS_H_
#define PLACEGRAPH_CLIENT_EVAL_SEGMENT_OBJECTS_H_

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"

namespace placegraph::eval {

// One keyframe of a segment as the robot has it.
struct SegmentFrame {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // SLAM estimate
  double yaw = 0;                                      // SLAM estimate; the camera looks along it
  std::vector<core::Detection> detections;
  // Per detection, the simulator's true object id (0: a false positive). Only the interim
  // estimator and the evaluation's diagnostics read it; a robot has no such thing.
  std::vector<uint32_t> true_object_ids;
};

// An object placed in the SLAM frame.
struct PlacedSighting {
  uint16_t class_id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  uint32_t true_object_id = 0;  // for diagnostics; 0 when unknown or spurious
};

using SegmentObjectEstimator = std::function<std::vector<PlacedSighting>(const std::vector<SegmentFrame>& frames)>;

// INTERIM, until the edge-objects estimator (service/mapping/edge_objects) is merged: detections
// are associated by the simulator's true object id (perfect tracking), and each object is placed
// where its bearing rays from the SLAM poses meet (least squares, the pin-hole bearings of Fig. 4
// from two or more keyframes whose rays differ by at least min_ray_spread_deg). Its class is the
// one most of its detections report. Detector false positives (id 0) are never associated, so
// they place nothing; the caller adds spurious objects itself.
std::vector<PlacedSighting> InterimTriangulatedObjects(const std::vector<SegmentFrame>& frames,
                                                       double min_ray_spread_deg = 3.0, double max_range_m = 8.0);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_SEGMENT_OBJECTS_H_
