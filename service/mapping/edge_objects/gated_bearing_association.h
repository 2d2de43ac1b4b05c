// Our association (the default): a track that triangulates predicts the bearing it must be seen at
// from the new keyframe, and a detection within a gate of it continues the track; a track of one
// detection takes the detection whose map-frame ray turned least, if the two rays can still meet.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_GATED_BEARING_ASSOCIATION_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_GATED_BEARING_ASSOCIATION_H_

#include "service/mapping/edge_objects/edge_object_options.h"
#include "service/mapping/edge_objects/track_association_interface.h"

namespace placegraph::mapping::edge_objects {

class GatedBearingAssociation final : public TrackAssociationInterface {
 public:
  explicit GatedBearingAssociation(const EdgeObjectOptions& options) : options_(options) {}

  std::vector<std::pair<size_t, size_t>> Associate(const std::vector<TrackHead>& tracks,
                                                   const std::vector<KeyframeMotion>& motions,
                                                   const std::vector<SeenDetection>& detections) const override;

 private:
  // The pair's cost (radians off the prediction), none outside the gate.
  std::optional<double> Cost(const TrackHead& track, const KeyframeMotion& motion, const SeenDetection& detection) const;

  EdgeObjectOptions options_;
};

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_GATED_BEARING_ASSOCIATION_H_
