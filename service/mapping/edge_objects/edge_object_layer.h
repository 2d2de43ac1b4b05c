// Edge objects of one map from every robot's keyframes and detections: each robot's tracks
// (ObjectTracker), placed on the corridor edge the robot was traversing when it saw them, merged
// into the map's EdgeObjectStore once that pass is complete. The junction mapper feeds it in the
// mapping worker's order (replay included), so the objects do not depend on DDS timing.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_LAYER_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_LAYER_H_

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/mapping/edge_objects/edge_object_options.h"
#include "service/mapping/edge_objects/edge_object_store.h"
#include "service/mapping/edge_objects/object_tracker.h"
#include "service/mapping/edge_objects/track_association_interface.h"

namespace placegraph::mapping::edge_objects {

class EdgeObjectLayer {
 public:
  // `association` (null: the gated bearing rule of `options`) outlives the layer; `geometry_of`
  // gives an edge as it is now. Options must be valid.
  EdgeObjectLayer(const EdgeObjectOptions& options, EdgeGeometryOf geometry_of,
                  const TrackAssociationInterface* association = nullptr);
  ~EdgeObjectLayer();

  // A robot's keyframe, in that robot's id order (a repeat or an older id changes nothing).
  void AddKeyframe(const core::Keyframe& keyframe);
  // The detections of the robot's newest keyframe (of another keyframe: ignored).
  void AddDetections(const core::DetectionSet& detections);
  // The robot has just traversed `edge_id` starting at junction `from_junction`.
  void AddTraversal(const std::string& robot_id, uint64_t edge_id, uint64_t from_junction);
  // The edge is gone: its objects and the passes along it too.
  void RemoveEdge(uint64_t edge_id);
  // Ends every track and completes every pass (the map went quiet: a point of the mapping log).
  void Flush();

  EdgeObjectStore& store() { return store_; }
  const EdgeObjectStore& store() const { return store_; }
  const EdgeGeometryOf& geometry_of() const { return geometry_of_; }
  // Every track that ended, with its robot, for evaluation (null: none kept).
  void KeepEndedTracks(std::vector<std::pair<std::string, TrackedObject>>* sink) { ended_sink_ = sink; }

 private:
  struct Pass {
    uint64_t edge_id = 0;
    uint64_t from_junction = 0;  // where the robot started along it
    uint64_t end_keyframe = 0;  // the robot's newest keyframe when it was traversed
    std::vector<PassObject> objects;
  };
  struct Robot;

  static int8_t SignOf(const Pass& pass, const EdgeGeometry& edge);
  // Processes the robot's held keyframe with the detections it got.
  void Step(const std::string& robot_id, Robot& robot);
  // Places ended tracks on a pass whose edge the robot was on while seeing them, or holds them.
  void Place(Robot& robot, std::vector<TrackedObject> ended, const std::string& robot_id);
  bool TryPlace(Pass& pass, const TrackedObject& object) const;
  // Completes the passes no open track can still add to.
  void Complete(Robot& robot, bool all);

  EdgeObjectOptions options_;
  EdgeGeometryOf geometry_of_;
  std::unique_ptr<TrackAssociationInterface> own_association_;
  const TrackAssociationInterface* association_;
  EdgeObjectStore store_;
  std::map<std::string, std::unique_ptr<Robot>> robots_;
  std::vector<std::pair<std::string, TrackedObject>>* ended_sink_ = nullptr;
};

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_EDGE_OBJECT_LAYER_H_
