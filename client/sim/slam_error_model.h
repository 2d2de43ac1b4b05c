// What a visual SLAM front end gets wrong: a pose that drifts and jitters, landmarks it
// misses, descriptor bits that flip, and episodes where tracking is lost. SimulateRun applies it.
#ifndef PLACEGRAPH_CLIENT_SIM_SLAM_ERROR_MODEL_H_
#define PLACEGRAPH_CLIENT_SIM_SLAM_ERROR_MODEL_H_

#include <cstdint>
#include <vector>

#include "client/sim/rng.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct SlamErrorOptions {
  double drift_xy_m_per_sqrt_m = 0.0;     // random-walk position drift per sqrt(metre) driven
  double drift_yaw_deg_per_sqrt_m = 0.0;  // random-walk heading drift per sqrt(metre) driven
  double noise_xy_m = 0.0;                // white position noise per keyframe (std dev)
  double noise_yaw_deg = 0.0;             // white heading noise per keyframe (std dev)
  bool loop_closure_resets_drift = true;  // a loop closure zeroes the drift (a relocalization always does)
  double landmark_dropout = 0.0;          // chance each visible landmark is missing from a keyframe
  double descriptor_bit_flip = 0.0;       // chance each descriptor bit is flipped on observation
  double lost_probability = 0.0;          // chance per keyframe that tracking is lost after it
  double lost_min_distance_m = 1.0;       // a lost robot drives this far at least ...
  double lost_max_distance_m = 4.0;       // ... and at most this far before it relocalizes

  // Names the broken rule: noises and distances >= 0, probabilities in [0, 1],
  // lost_min_distance_m <= lost_max_distance_m.
  Status Validate() const;
};

// The pose error of one robot over its run: a drift that grows with distance driven plus
// white noise per keyframe. One per robot, driven in keyframe order.
class PoseErrorModel {
 public:
  PoseErrorModel(const SlamErrorOptions& options, Rng rng);

  // The estimate SLAM reports for `true_pose` after driving `driven_m` since the last call.
  core::Pose Estimate(const core::Pose& true_pose, double driven_m);
  // Drift back to zero: SimulateRun calls it on relocalization, and on a loop closure when
  // loop_closure_resets_drift.
  void Reset();

 private:
  SlamErrorOptions options_;
  Rng rng_;
  double drift_x_ = 0.0, drift_y_ = 0.0, drift_yaw_ = 0.0;
};

// Drops each id with the dropout probability; keeps the order.
std::vector<uint64_t> DropLandmarks(const std::vector<uint64_t>& ids, double dropout, Rng& rng);

// Flips each bit of `descriptors` with probability `p`.
void FlipDescriptorBits(std::vector<uint8_t>& descriptors, double p, Rng& rng);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_SLAM_ERROR_MODEL_H_
