#include "bench/ingest/sample_set.h"

namespace placegraph::bench {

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
