// One robot's detections followed from keyframe to keyframe per class (§3.2), each track's
// bearings triangulated into a map-frame position (Fig. 4). The edge-object layer keeps one per
// robot and feeds it that robot's keyframes in id order, so DDS timing cannot change a track.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_OBJECT_TRACKER_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_OBJECT_TRACKER_H_

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "service/core/ingest_messages.h"
#include "service/mapping/edge_objects/edge_object_options.h"
#include "service/mapping/edge_objects/track_association_interface.h"

namespace placegraph::mapping::edge_objects {

// A track that ended: its class, where its rays meet, and who saw it from where.
struct TrackedObject {
  uint16_t class_id = 0;
  std::optional<Eigen::Vector2d> position;  // none: too few detections, or rays that do not meet
  Eigen::Vector2d observer_position = Eigen::Vector2d::Zero();  // mean camera position of its detections
  Eigen::Vector2d travel_direction = Eigen::Vector2d::UnitX();  // mean heading of the robot meanwhile (unit)
  std::vector<std::pair<uint64_t, size_t>> members;  // (keyframe id, index in that keyframe's detections)
  uint64_t first_keyframe = 0, last_keyframe = 0;
};

class ObjectTracker {
 public:
  // `association` outlives the tracker. Options must be valid.
  ObjectTracker(const EdgeObjectOptions& options, const TrackAssociationInterface* association);

  // The robot's next keyframe (a higher id than the last) at `position`, `yaw`, with its
  // detections (empty when none came): returns the tracks that ended before it.
  std::vector<TrackedObject> AddKeyframe(uint64_t keyframe_id, const Eigen::Vector2d& position, double yaw,
                                         const std::vector<core::Detection>& detections);
  // Ends every open track (the run paused: a defined point of the mapping log).
  std::vector<TrackedObject> Finish();

  // The first keyframe of the oldest open track; none when no track is open.
  std::optional<uint64_t> oldest_open_keyframe() const;

 private:
  struct Track {
    TrackHead head;
    std::vector<CameraRay> rays;
    Eigen::Vector2d observer_sum = Eigen::Vector2d::Zero();
    Eigen::Vector2d heading_sum = Eigen::Vector2d::Zero();
    std::vector<std::pair<uint64_t, size_t>> members;
    uint64_t last_frame = 0;  // frame_ at its newest detection
  };

  void Extend(Track& track, const SeenDetection& seen, uint64_t keyframe_id, size_t index,
              const Eigen::Vector2d& position, double yaw, const Eigen::Vector2d& displacement_px);
  TrackedObject Ended(const Track& track) const;

  EdgeObjectOptions options_;
  const TrackAssociationInterface* association_;
  std::vector<Track> open_;
  uint64_t frame_ = 0;  // keyframes taken
};

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_OBJECT_TRACKER_H_
