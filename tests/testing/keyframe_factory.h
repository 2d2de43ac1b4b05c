// Builds valid robot samples for the integration and unit tests: a robot driving a straight
// line, 200 landmark ids a keyframe by default.
#ifndef PLACEGRAPH_TESTS_TESTING_KEYFRAME_FACTORY_H_
#define PLACEGRAPH_TESTS_TESTING_KEYFRAME_FACTORY_H_

#include <string>

#include "service/core/ingest_messages.h"

namespace placegraph::testing {

// When and where the robot takes keyframe `keyframe_id`: every 0.5 s, 0.5 m further along x.
inline int64_t StampOf(uint64_t keyframe_id) { return static_cast<int64_t>(keyframe_id) * 500'000'000; }
inline core::Pose PoseOf(uint64_t keyframe_id) {
  return core::Pose::Planar(0.5 * static_cast<double>(keyframe_id), 1.0, 0.1);
}

inline core::Keyframe MakeKeyframe(const std::string& map_id, const std::string& robot_id,
                                   uint64_t keyframe_id, size_t landmarks = 200) {
  core::Keyframe k;
  k.map_id = map_id;
  k.robot_id = robot_id;
  k.keyframe_id = keyframe_id;
  k.stamp_ns = StampOf(keyframe_id);
  k.pose = PoseOf(keyframe_id);
  for (size_t i = 0; i < landmarks; ++i) k.landmark_ids.push_back(keyframe_id * 10 + i);
  return k;
}

// What the robot's camera saw at `keyframe_id`: one chair.
inline core::DetectionSet MakeDetections(const std::string& map_id, const std::string& robot_id,
                                         uint64_t keyframe_id) {
  core::DetectionSet d;
  d.map_id = map_id;
  d.robot_id = robot_id;
  d.keyframe_id = keyframe_id;
  d.stamp_ns = StampOf(keyframe_id);
  core::Detection chair;
  chair.class_id = 56;  // COCO "chair"
  chair.confidence = 0.9f;
  chair.bbox_cx = chair.bbox_cy = 0.5f;
  chair.bbox_w = chair.bbox_h = 0.2f;
  d.detections.push_back(chair);
  return d;
}

// The laser scan taken at `keyframe_id`, where MakeKeyframe puts it: 360 beams, walls 2 m away.
inline core::Scan MakeScan(const std::string& map_id, const std::string& robot_id, uint64_t keyframe_id) {
  core::Scan s;
  s.map_id = map_id;
  s.robot_id = robot_id;
  s.scan_id = keyframe_id;
  s.keyframe_id = keyframe_id;
  s.stamp_ns = StampOf(keyframe_id);
  s.pose = PoseOf(keyframe_id);
  s.angle_min_rad = -3.14159265f;
  s.angle_increment_rad = 2.f * 3.14159265f / 360.f;
  s.range_max_m = 10.f;
  s.ranges_m.assign(360, 2.f);
  s.qualities.assign(360, 1.f);
  return s;
}

}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_TESTING_KEYFRAME_FACTORY_H_
