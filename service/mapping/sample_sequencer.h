// Puts one map's samples in the order that defines its map, whatever order DDS delivered them in:
// each robot's keyframes in id order, each followed by its detections, scans and category vector,
// robots merged by stamp behind a watermark. The mapping worker feeds the segmenter through it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_SAMPLE_SEQUENCER_H_
#define PLACEGRAPH_SERVICE_MAPPING_SAMPLE_SEQUENCER_H_

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/status.h"

namespace placegraph::mapping {

// The rule (README "The map of a run"): a robot's keyframe is released once its detections and a
// scan of it have come, or its detection (scan) stream has passed it by stream_jitter_keyframes
// (a category vector goes with it when it came, and is not waited for), or once max_wait_keyframes later keyframes of that robot have (a loop
// closure at a keyframe goes just before the robot's next keyframe, its matched one released); of the
// robots' released-next keyframes the one with the lowest (stamp, robot id) goes first, once no
// other robot heard from can still send an older one: each other robot's newest keyframe is at
// least as new, or older by more than watermark_ns (that robot is late and is not waited for).
// Robots start at different moments, so within startup_ns of the map's first stamp a keyframe
// goes only once some keyframe startup_ns newer has come: a robot that starts then is heard from.
// A robot that lags by more than watermark_ns is still waited for while it was heard from within
// `silence` of the newest arrival (when the caller gives arrival times): a robot replaying a
// backlog, or a feeder faster than real time, is merged by stamp, not by how DDS interleaved it.
// The same samples give the same order whenever each keyframe's detections and scan come within
// max_wait_keyframes of it and no robot falls silent for `silence` (or lags by watermark_ns
// without arrival times) while others send.
struct SampleSequencerOptions {
  int max_wait_keyframes = 64;  // later keyframes of a robot after which a keyframe goes without its detections or scan
  // A robot's detection sets (scans) come in keyframe order give or take this many: once one of
  // keyframe k + this has come, k gets none (DDS delivers one writer's samples in order), whatever
  // the lag between the robot's topics.
  int stream_jitter_keyframes = 8;
  int64_t watermark_ns = 5'000'000'000;  // a robot whose newest keyframe is older than this is not waited for
  int64_t startup_ns = 2'000'000'000;    // robots heard from this soon after the map's first keyframe are waited for
  // A robot heard from this recently (arrival time) is waited for however far it lags; 0: off.
  std::chrono::milliseconds silence{2000};
  size_t max_held_keyframes = 4096;  // past this, the oldest ready keyframe goes without the watermark
  size_t max_held_per_keyframe = 8;  // scans (or detection sets) kept for one keyframe not yet come

  // Names the broken rule: max_wait_keyframes >= 0, stream_jitter_keyframes >= 0, watermark_ns, startup_ns and silence >= 0, held limits >= 1.
  Status Validate() const;
};

class SampleSequencer {
 public:
  using Sample = std::variant<core::Keyframe, core::DetectionSet, core::Scan, core::LoopClosure, core::CategoryVector>;
  using Clock = std::chrono::steady_clock;

  // `options` must validate (asserted).
  explicit SampleSequencer(const SampleSequencerOptions& options);

  // Takes one sample (any map id: one sequencer serves one map); returns the samples it releases
  // now, in the order the segmenter is to take them. A keyframe id at or below its robot's newest
  // released one, and what refers only to it, is released at once (the segmenter ignores it).
  // `arrived` (non-decreasing; none for an offline feed) is when the sample came: the silence rule.
  std::vector<Sample> Add(Sample sample, std::optional<Clock::time_point> arrived = std::nullopt);

  // Releases everything held, by the same rules without waiting (the map has been quiet, or the
  // service stops): keyframes without their detections, loop closures to keyframes never sent.
  std::vector<Sample> Drain();

  size_t held_keyframes() const { return held_keyframes_; }
  // Nothing is held: no keyframe, detection set, scan or loop closure.
  bool empty() const;

 private:
  struct KeyframeSlot {
    std::optional<core::Keyframe> keyframe;
    std::vector<core::DetectionSet> detections;
    std::vector<core::Scan> scans;
    std::vector<core::CategoryVector> vectors;
  };
  struct RobotQueue {
    std::map<uint64_t, KeyframeSlot> slots;       // by keyframe id, held
    std::optional<uint64_t> released;             // newest keyframe id released
    std::optional<int64_t> newest_stamp_ns;       // newest keyframe stamp seen
    std::optional<Clock::time_point> heard;       // arrival of its newest sample
    std::optional<uint64_t> detections_through;   // highest keyframe id of a detection set that came
    std::optional<uint64_t> scans_through;        // highest keyframe id of a scan that came
  };

  // The robot's next keyframe to release and whether it may go (complete, or waited for long enough).
  std::optional<uint64_t> ReadyHead(const RobotQueue& robot, bool draining) const;
  // Releases what the rules allow; `draining` ignores the waits.
  void Release(bool draining, std::vector<Sample>& out);
  void ReleaseKeyframe(RobotQueue& robot, uint64_t id, std::vector<Sample>& out);
  void ReleaseClosures(bool draining, std::vector<Sample>& out);
  bool Released(const std::string& robot, uint64_t keyframe_id) const;
  // Keeps a detection set or scan of a keyframe not released yet (false: it goes on at once, its
  // keyframe released already or max_held_per_keyframe kept for it).
  template <typename T>
  bool Hold(const std::string& robot, uint64_t keyframe_id, std::vector<T> KeyframeSlot::*held, T& sample);

  SampleSequencerOptions options_;
  std::map<std::string, RobotQueue> robots_;  // by robot id: ties in stamp go to the lower id
  std::deque<core::LoopClosure> closures_;    // waiting for their keyframes, oldest first
  std::optional<int64_t> first_stamp_ns_;     // of the map's first keyframe
  std::optional<int64_t> newest_stamp_ns_;    // of any robot's newest keyframe
  std::optional<Clock::time_point> now_;      // the newest arrival time given
  size_t held_keyframes_ = 0;
};

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_SAMPLE_SEQUENCER_H_
