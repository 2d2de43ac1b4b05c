// Samples that name a keyframe the service has not received yet (detections, keyframe scans,
// loop closures: separate topics, so they may overtake their keyframe), held until it comes,
// for a bounded time and in bounded number. IngestPipeline owns one and calls it under its lock.
#ifndef PLACEGRAPH_SERVICE_INGEST_HELD_SAMPLES_H_
#define PLACEGRAPH_SERVICE_INGEST_HELD_SAMPLES_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/service_messages.h"

namespace placegraph::ingest {

using HeldPayload = std::variant<core::DetectionSet, core::Scan, core::LoopClosure, core::CategoryVector>;

struct HeldSample {
  std::string map_id;
  std::string robot_id;      // the robot whose keyframe it waits for (a loop closure's matched one)
  uint64_t keyframe_id = 0;  // that keyframe
  int64_t held_since_ns = 0;
  HeldPayload payload;       // its sender is the payload's robot_id
};

// The robot that sent a held sample.
const std::string& SenderOf(const HeldSample& sample);

// What Hold did: whether it holds the new sample, and the older samples it let go to make room
// (the pipeline refuses each to its sender).
struct HoldOutcome {
  bool held = false;
  std::vector<HeldSample> released;
};

// Not thread-safe: the pipeline's lock guards it.
class HeldSamples {
 public:
  // Bounds in samples and in bytes (the samples' approximate memory), in all and per sender.
  struct Bounds {
    size_t samples = 100000;                    // in all
    size_t samples_per_robot = 20000;           // from one sender
    size_t bytes = size_t{256} << 20;           // in all
    size_t bytes_per_robot = size_t{32} << 20;  // from one sender
  };
  explicit HeldSamples(Bounds bounds) : bounds_(bounds) {}

  // Holds the sample. When its sender's bound would be passed, the sender's oldest samples are
  // released first; when the total would be, the oldest of the sender holding the most (in the
  // bound that binds) are: a flooding robot pushes out its own samples, never another's. Not held
  // (and nothing released) only when the sample alone passes the per-robot bound.
  HoldOutcome Hold(HeldSample sample);

  // The held detection set of the keyframe, if any.
  const core::DetectionSet* FindDetections(const std::string& map_id, const std::string& robot_id,
                                           uint64_t keyframe_id) const;

  // Removes and returns the robot's samples waiting for keyframes up to `keyframe_id`, in
  // keyframe order (arrival order within one keyframe).
  std::vector<HeldSample> TakeUpTo(const std::string& map_id, const std::string& robot_id,
                                   uint64_t keyframe_id);

  // Removes and returns every sample held since before `held_before_ns` that waits for a robot
  // `stale(map_id, robot_id)` says has stopped sending keyframes.
  std::vector<HeldSample> TakeHeldBefore(
      int64_t held_before_ns,
      const std::function<bool(const std::string&, const std::string&)>& stale);

  size_t size() const { return samples_.size(); }
  size_t bytes() const { return total_.bytes; }  // their approximate memory

 private:
  using Key = std::tuple<std::string, std::string, uint64_t>;  // (map, robot, keyframe)
  using Sender = std::pair<std::string, std::string>;          // (map, sender)
  struct Entry {
    HeldSample sample;
    uint64_t order = 0;  // arrival order: lower is older
    size_t bytes = 0;
  };
  using Samples = std::multimap<Key, Entry>;
  struct Usage {
    size_t samples = 0;
    size_t bytes = 0;
    std::map<uint64_t, Samples::iterator> by_age;  // the sender's samples, oldest first
  };
  // Removes the entry from every index and returns its sample.
  HeldSample Remove(Samples::iterator it);
  // The sender holding the most samples (or bytes), for the total bound.
  const Sender& Heaviest(bool by_bytes) const;

  const Bounds bounds_;
  Samples samples_;
  std::map<Sender, Usage> per_robot_;
  Usage total_;  // its by_age is unused
  uint64_t next_order_ = 0;
};

// What a reject of a held sample names: its kind, and a scan's own id or the keyframe id of the others.
core::SampleKind KindOf(const HeldPayload& payload);
uint64_t SampleIdOf(const HeldSample& held);
// FNV-1a over the detections' fields: equal sets, equal digests (a replayed set is told from a second one).
uint64_t DigestOf(const std::vector<core::Detection>& detections);

}  // namespace placegraph::ingest

#endif  // PLACEGRAPH_SERVICE_INGEST_HELD_SAMPLES_H_
