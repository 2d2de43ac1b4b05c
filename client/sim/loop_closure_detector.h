// Simulated place recognition: when a robot comes back near a keyframe of its own (from a
// while ago) or of another robot, a loop closure is reported with some recall. SimulateRun calls it.
#ifndef PLACEGRAPH_CLIENT_SIM_LOOP_CLOSURE_DETECTOR_H_
#define PLACEGRAPH_CLIENT_SIM_LOOP_CLOSURE_DETECTOR_H_

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "client/sim/rng.h"
#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct LoopClosureOptions {
  bool enabled = true;
  double recall = 0.8;                 // chance a re-entry is reported
  double match_radius_m = 1.0;         // an old keyframe this close (true positions) is the same place
  double max_yaw_difference_deg = 60.0;  // ... and facing within this angle
  int min_keyframe_gap = 30;           // own keyframes this recent are not "before"
  int cooldown_keyframes = 20;         // after a re-entry, no new one for this many keyframes
  double score_min = 0.5;              // scores are drawn in [score_min, 1)

  // Names the broken rule: recall and score_min in [0, 1], radius > 0, yaw in (0, 180],
  // gap and cooldown >= 0.
  Status Validate() const;
};

// Keyframes seen so far (fleet order) and the re-entry decision for each new one.
class LoopClosureDetector {
 public:
  explicit LoopClosureDetector(const LoopClosureOptions& options);

  // Considers keyframe `keyframe_id` of robot `robot` (index) at the true pose, then
  // remembers it. A re-entry is the nearest remembered keyframe in the same room within the
  // radius and yaw limits (not the robot's own recent ones), outside the robot's cooldown;
  // it is reported with probability `recall` and returns the match. Fleet order in, please.
  struct Match {
    size_t robot = 0;
    uint64_t keyframe_id = 0;
    core::Pose true_pose;
  };
  std::optional<Match> Observe(size_t robot, uint64_t keyframe_id, uint32_t room_label, const core::Pose& true_pose,
                               Rng& rng);

 private:
  struct Seen {
    size_t robot;
    uint64_t keyframe_id;
    uint64_t sequence;  // the robot's keyframe count when seen
    uint32_t room_label;
    core::Pose pose;
  };
  static int64_t BucketKey(int64_t bx, int64_t by) { return bx * 1'000'003 + by; }

  LoopClosureOptions options_;
  std::vector<Seen> seen_;
  std::unordered_map<int64_t, std::vector<size_t>> buckets_;  // seen_ indices per match_radius square
  std::vector<uint64_t> counts_;          // keyframes observed per robot
  std::vector<uint64_t> last_reentry_;    // the robot's sequence at its last re-entry, + 1 (0: none)
};

// The pose of `current` in the frame of `matched`: what a loop closure reports.
core::Pose RelativePose(const core::Pose& matched, const core::Pose& current);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_LOOP_CLOSURE_DETECTOR_H_
