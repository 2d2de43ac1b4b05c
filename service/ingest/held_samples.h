// Samples that name a keyframe the service has not received yet (detections, keyframe scans,
// loop closures: separate topics, so they may overtake their keyframe), held until it comes,
// for a bounded time and in bounded number. IngestPipeline owns one and calls it under its lock.
#ifndef PLACEGRAPH_SERVICE_INGEST_HELD_SAMPLES_H_
#define PLACEGRAPH_SERVICE_INGEST_HELD_SAMPLES_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "service/core/ingest_messages.h"

namespace placegraph::ingest {

using HeldPayload = std::variant<core::DetectionSet, core::Scan, core::LoopClosure>;

struct HeldSample {
  std::string map_id;
  std::string robot_id;
  uint64_t keyframe_id = 0;  // the robot's keyframe it waits for
  int64_t held_since_ns = 0;
  HeldPayload payload;
};

// Not thread-safe: the pipeline's lock guards it.
class HeldSamples {
 public:
  HeldSamples(size_t max_total, size_t max_per_robot)
      : max_total_(max_total), max_per_robot_(max_per_robot) {}

  // False (and nothing held) when the total or the robot's bound is reached.
  bool Hold(HeldSample sample);

  // The held detection set of the keyframe, if any.
  const core::DetectionSet* FindDetections(const std::string& map_id, const std::string& robot_id,
                                           uint64_t keyframe_id) const;

  // Removes and returns the robot's samples waiting for keyframes up to `keyframe_id`, in
  // keyframe order (arrival order within one keyframe).
  std::vector<HeldSample> TakeUpTo(const std::string& map_id, const std::string& robot_id,
                                   uint64_t keyframe_id);

  // Removes and returns every sample held since before `held_before_ns`.
  std::vector<HeldSample> TakeHeldBefore(int64_t held_before_ns);

  size_t size() const { return samples_.size(); }

 private:
  using Key = std::tuple<std::string, std::string, uint64_t>;  // (map, robot, keyframe)
  void Forget(const HeldSample& sample);

  const size_t max_total_;
  const size_t max_per_robot_;
  std::multimap<Key, HeldSample> samples_;
  std::map<std::pair<std::string, std::string>, size_t> per_robot_;
};

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_HELD_SAMPLES_H_
