// 360ST-Mapping (all of §III) as an online place segmenter shared by many robots: the change
// test against a scene reference, joins of places other robots made, tracking-lost handling and
// the three culling steps. CreatePlaceSegmenter makes it for the mapping worker and placegraph-eval.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_ST360_SEGMENTER_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_ST360_SEGMENTER_H_

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "service/mapping/place_segmenter_interface.h"
#include "service/mapping/st360/change_log.h"
#include "service/mapping/st360/change_probability.h"
#include "service/mapping/st360/covisibility_calibration.h"
#include "service/mapping/st360/doorway_detector.h"
#include "service/mapping/st360/doorway_passage.h"
#include "service/mapping/st360/global_merger.h"
#include "service/mapping/st360/keyframe_store.h"
#include "service/mapping/st360/known_place_matcher.h"
#include "service/mapping/st360/local_consistency_filter.h"
#include "service/mapping/st360/loop_closure_correction.h"
#include "service/mapping/st360/place_affinity.h"
#include "service/mapping/st360/place_extent_index.h"
#include "service/mapping/st360/place_graph_builder.h"
#include "service/mapping/st360/scene_reference_selector.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class St360Segmenter final : public PlaceSegmenterInterface {
 public:
  // `options` must validate (asserted).
  explicit St360Segmenter(const St360Options& options);

  // A keyframe's place is decided once its DetectionSet has come or max_detection_wait_keyframes
  // later keyframes of its robot have (Flush decides the rest); until then PlaceOf is nullopt and
  // a later call reports it with kKeyframeAssigned. Repeated or out-of-order keyframe ids of a
  // robot are ignored. A keyframe with tracking kLost gets no place.
  std::vector<core::PlaceChange> AddKeyframe(const core::Keyframe& keyframe) override;
  // Detections for a keyframe not yet added are held (a few per robot) until it comes; a second
  // DetectionSet for one keyframe is ignored.
  std::vector<core::PlaceChange> AddDetections(const core::DetectionSet& detections) override;
  // Applied once both keyframes are decided; closures naming a keyframe never added are ignored.
  std::vector<core::PlaceChange> AddLoopClosure(const core::LoopClosure& loop_closure) override;
  // Kept (the newest few per robot) until the step from its keyframe to the robot's next decided
  // one is judged: a step through a doorway changes the scene (departure §11).
  std::vector<core::PlaceChange> AddScan(const core::Scan& scan) override;
  // Decides every waiting keyframe and runs the global merge over every changed place.
  std::vector<core::PlaceChange> Flush() override;

  const std::map<uint64_t, core::Place>& places() const override { return graph_.places(); }
  const std::map<uint64_t, core::PlaceEdge>& edges() const override { return graph_.edges(); }
  std::optional<uint64_t> PlaceOf(const core::KeyframeRef& keyframe) const override;
  // Keyframes whose landmark ids are still kept (all of them without release_landmarks).
  size_t keyframes_with_landmarks() const { return store_.size() - landmarks_released_; }

 private:
  struct RobotState {
    RobotState(const SceneReferenceOptions& scene_reference, const DoorwayOptions& doorway)
        : selector(scene_reference), passage(doorway) {}
    SceneReferenceSelector selector;
    DoorwayPassage passage;                        // its scans and passages through doorways
    std::deque<uint32_t> pending;                  // added, not yet decided, in id order
    std::vector<core::DetectionSet> early;         // detections that came before their keyframe
    std::optional<uint32_t> newest;                // seq of the newest added
    uint64_t place = 0;                            // place of its newest placed keyframe
    std::optional<uint32_t> last_reference;        // scene reference of its newest decision
    std::optional<uint32_t> last_decided;          // its newest decided keyframe with a place
    bool lost = false;                             // a kLost keyframe came, no resume yet
  };

  void Drain(uint32_t robot, bool flush);
  void Decide(uint32_t seq);
  // Puts keyframe `seq` in live place `place`; `from` (when not 0) is the place its robot walked
  // from, which gets an edge; `leads` when the keyframe starts the robot's stay in the place.
  void PlaceKeyframe(uint32_t seq, uint64_t place, uint64_t from, bool leads);
  // Whether the robot's step from its last decided keyframe to `seq` went through a doorway.
  bool StepThroughDoorway(const RobotState& robot, uint32_t seq) const;
  // Robot `robot`'s passage `ended` through a doorway ends with the robot in live `place`.
  void EndPassage(uint32_t robot, const DoorwayPassage::Ended& ended, uint64_t place);
  // The robot's keyframes from excursion.first up to `end` (the step back out) were in a room the
  // change test missed, inside live `place`: they become a place of their own.
  void SplitExcursion(uint32_t robot, uint64_t place, const DoorwayPassage::Excursion& excursion, uint32_t end);
  // A doorway lies between the two live places (crossed separating_crossings times).
  bool Separated(uint64_t a, uint64_t b) const;
  // A grid or the index no longer holds keyframe `seq`; the last one to let go frees its landmarks.
  void LetGo(uint32_t seq);
  void MergePlaces(uint64_t source, uint64_t target);
  void CheckLocalConsistency(uint32_t seq);
  void RecordAffinity(uint32_t seq);
  void RunGlobalMerge();
  // Loop closures whose keyframes are decided now are judged.
  void RetryLoopClosures();
  bool Occupied(uint64_t place) const;
  RobotState& Robot(const std::string& robot_id);

  // The change test with this map's calibration.
  ChangeEvidence Change(uint32_t current, uint32_t reference) const;

  St360Options options_;
  CovisibilityCalibration calibration_;  // before merger_, which keeps a reference to it
  KeyframeStore store_;
  PlaceGraphBuilder graph_;
  PlaceExtentIndex index_;
  LocalConsistencyFilter local_;
  GlobalMerger merger_;
  PlaceAffinity affinity_;
  PlaceAffinity doorways_;  // per pair of live places, the doorway crossings between them (pairs)
  KnownPlaceMatcher matcher_;       // over store_, index_ and graph_
  LoopClosureCorrection closures_;  // over store_ and graph_
  size_t landmarks_released_ = 0;      // keyframes whose landmark ids were freed
  std::deque<RobotState> robots_;  // by KeyframeStore robot index; a deque: a new robot moves no grid
  ChangeLog log_;
  uint32_t call_first_seq_ = 0;  // keyframes from this seq on were added by the current call
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_ST360_SEGMENTER_H_
