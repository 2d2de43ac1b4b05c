// Constructed input for the segmenter tests: keyframes on a line with chosen landmark sets, and
// detection sets. Only the tests beside this header include it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_TEST_KEYFRAMES_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_TEST_KEYFRAMES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "service/core/ingest_messages.h"

namespace placegraph::mapping::st360::testing {

// Landmark ids first..first+count-1: a room's walls.
inline std::vector<uint64_t> Walls(uint64_t first, uint64_t count) {
  std::vector<uint64_t> ids;
  for (uint64_t i = 0; i < count; ++i) ids.push_back(first + i);
  return ids;
}

inline core::Keyframe Kf(const std::string& robot, uint64_t id, double x, double y, std::vector<uint64_t> landmarks,
                         core::TrackingState tracking = core::TrackingState::kOk) {
  core::Keyframe k;
  k.map_id = "test";
  k.robot_id = robot;
  k.keyframe_id = id;
  k.stamp_ns = static_cast<int64_t>(id) * 1000;
  k.pose = core::Pose::Planar(x, y, 0.0);
  k.tracking = tracking;
  k.landmark_ids = std::move(landmarks);
  return k;
}

inline core::DetectionSet Dets(const std::string& robot, uint64_t id, const std::vector<uint16_t>& classes) {
  core::DetectionSet d;
  d.map_id = "test";
  d.robot_id = robot;
  d.keyframe_id = id;
  for (uint16_t c : classes) {
    core::Detection det;
    det.class_id = c;
    det.confidence = 0.9f;
    d.detections.push_back(det);
  }
  return d;
}

}  // namespace placegraph::mapping::st360::testing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_TEST_KEYFRAMES_H_
