#include "bench/ingest/sample_set.h"

namespace placegraph::bench {
namespace {

// A CDR string: its length, its characters and the terminating zero, padded to 4.
int StringBytes(const std::string& text) { return 4 + ((static_cast<int>(text.size()) + 1 + 3) / 4) * 4; }

// Encapsulation, map and robot ids, padding to 8, id and stamp.
int HeaderBytes(const std::string& map_id, const std::string& robot_id) {
  return ((4 + StringBytes(map_id) + StringBytes(robot_id) + 7) / 8) * 8 + 16;
}

}  // namespace

int WireBytes(const core::Keyframe& keyframe) {
  // Pose (7 doubles), tracking, landmark count (+ padding to 8), ids, descriptor count and bytes.
  return HeaderBytes(keyframe.map_id, keyframe.robot_id) + 56 + 8 +
         8 * static_cast<int>(keyframe.landmark_ids.size()) + 4 +
         static_cast<int>(keyframe.descriptors.size());
}

int WireBytes(const core::DetectionSet& detections) {
  // Count, then per detection a short, padding and six floats.
  return HeaderBytes(detections.map_id, detections.robot_id) + 4 +
         28 * static_cast<int>(detections.detections.size());
}

std::vector<RobotSamples> MakeSampleSet(const SampleSetOptions& options) {
  std::vector<RobotSamples> set;
  for (int r = 1; r <= options.robots; ++r) {
    RobotSamples robot;
    robot.robot_id = "bench-robot-" + std::to_string(r);
    for (int k = 1; k <= options.keyframes_per_robot; ++k) {
      core::Keyframe kf;
      kf.map_id = options.map_id;
      kf.robot_id = robot.robot_id;
      kf.keyframe_id = static_cast<uint64_t>(k);
      kf.stamp_ns = int64_t{k} * 100'000'000;
      kf.pose = core::Pose::Planar(0.25 * k, 1.5 * r, 0.01 * k);
      kf.landmark_ids.reserve(static_cast<size_t>(options.landmarks));
      for (int i = 0; i < options.landmarks; ++i) {
        kf.landmark_ids.push_back(static_cast<uint64_t>(k) * 7 + static_cast<uint64_t>(i));
      }
      core::DetectionSet ds;
      ds.map_id = options.map_id;
      ds.robot_id = robot.robot_id;
      ds.keyframe_id = kf.keyframe_id;
      ds.stamp_ns = kf.stamp_ns;
      for (int d = 0; d < options.detections; ++d) {
        core::Detection det;
        det.class_id = static_cast<uint16_t>((k + d) % 80);
        det.confidence = 0.5f + 0.04f * static_cast<float>(d);
        det.bbox_cx = det.bbox_cy = 0.5f;
        det.bbox_w = det.bbox_h = 0.1f;
        det.bearing_rad = 0.1f * static_cast<float>(d - 5);
        ds.detections.push_back(det);
      }
      robot.keyframes.push_back(std::move(kf));
      robot.detections.push_back(std::move(ds));
    }
    set.push_back(std::move(robot));
  }
  return set;
}

}  // namespace placegraph::bench
