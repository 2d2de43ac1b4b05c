// What robots send: keyframes, detections, laser scans, loop closures and scene classifier vectors (wire topics,
// vendor-neutral). The transport adapters convert to and from the generated DDS types.
#ifndef PLACEGRAPH_SERVICE_CORE_INGEST_MESSAGES_H_
#define PLACEGRAPH_SERVICE_CORE_INGEST_MESSAGES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "service/core/map_categories.h"
#include "service/core/pose.h"

namespace placegraph::core {

enum class TrackingState : uint8_t { kOk = 0, kLost = 1, kRelocalized = 2 };
inline constexpr uint32_t kTrackingStateCount = 3;  // a received value at or above is refused

inline constexpr size_t kDescriptorBytes = 32;  // 256-bit binary descriptor per landmark

struct Keyframe {
  std::string map_id;
  std::string robot_id;
  uint64_t keyframe_id = 0;  // strictly increasing per (map, robot)
  int64_t stamp_ns = 0;
  Pose pose;
  TrackingState tracking = TrackingState::kOk;
  std::vector<uint64_t> landmark_ids;
  std::vector<uint8_t> descriptors;  // kDescriptorBytes per landmark id, or empty
};

struct Detection {
  uint16_t class_id = 0;
  float confidence = 0.f;
  float bbox_cx = 0.f, bbox_cy = 0.f, bbox_w = 0.f, bbox_h = 0.f;  // normalised image coordinates
  float bearing_rad = 0.f;  // left positive, from the camera axis
};

struct DetectionSet {
  std::string map_id;
  std::string robot_id;
  uint64_t keyframe_id = 0;
  int64_t stamp_ns = 0;
  std::vector<Detection> detections;
};

struct Scan {
  std::string map_id;
  std::string robot_id;
  uint64_t scan_id = 0;
  uint64_t keyframe_id = 0;  // 0 when none
  int64_t stamp_ns = 0;
  Pose pose;
  float angle_min_rad = 0.f;
  float angle_increment_rad = 0.f;
  float range_max_m = 0.f;
  std::vector<float> ranges_m;
  std::vector<float> qualities;  // same length as ranges_m
};

struct LoopClosure {
  std::string map_id;
  std::string robot_id;
  uint64_t keyframe_id = 0;
  std::string matched_robot_id;
  uint64_t matched_keyframe_id = 0;
  Pose relative_pose;
  float score = 0.f;
};

// A scene classifier's probability vector for one keyframe: one entry per category of the map's
// list, in its order (placegraph map create --categories); joined to the keyframe like detections.
struct CategoryVector {
  std::string map_id;
  std::string robot_id;
  uint64_t keyframe_id = 0;
  int64_t stamp_ns = 0;
  std::vector<float> probabilities;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_INGEST_MESSAGES_H_
