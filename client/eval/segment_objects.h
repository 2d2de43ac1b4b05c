// The objects a robot places along one travelled segment, from its keyframes' SLAM poses and
// detections: the daemon's own tracker and triangulation (service/mapping/edge_objects).
#ifndef PLACEGRAPH_CLIENT_EVAL_SEGMENT_OBJECTS_H_
#define PLACEGRAPH_CLIENT_EVAL_SEGMENT_OBJECTS_H_

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/mapping/edge_objects/edge_object_options.h"

namespace placegraph::eval {

// One keyframe of a segment as the robot has it.
struct SegmentFrame {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // SLAM estimate
  double yaw = 0;                                      // SLAM estimate; the camera looks along it
  std::vector<core::Detection> detections;
  // Per detection, the simulator's true object id (0: a false positive). Only the evaluation's
  // diagnostics read it; a robot has no such thing.
  std::vector<uint32_t> true_object_ids;
};

// An object placed in the SLAM frame.
struct PlacedSighting {
  uint16_t class_id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  uint32_t true_object_id = 0;  // the one most of its detections saw (diagnostics); 0: mostly false positives
};

using SegmentObjectEstimator = std::function<std::vector<PlacedSighting>(const std::vector<SegmentFrame>& frames)>;

// The frames in order through the edge-object layer's ObjectTracker (per-class tracking with
// `options.association`, least-squares triangulation of each track): every track that ended with
// a position, the open ones ended after the last frame. Options must be valid.
std::vector<PlacedSighting> TrackedSegmentObjects(const std::vector<SegmentFrame>& frames,
                                                  const mapping::edge_objects::EdgeObjectOptions& options = {});

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_SEGMENT_OBJECTS_H_
