#include "client/eval/segment_objects.h"

#include <map>

#include "service/mapping/edge_objects/gated_bearing_association.h"
#include "service/mapping/edge_objects/object_tracker.h"

namespace placegraph::eval {

std::vector<PlacedSighting> TrackedSegmentObjects(const std::vector<SegmentFrame>& frames,
                                                  const mapping::edge_objects::EdgeObjectOptions& options) {
  // The daemon's default association (EdgeObjectOptions::association); the SVM needs its model.
  const mapping::edge_objects::GatedBearingAssociation association(options);
  mapping::edge_objects::ObjectTracker tracker(options, &association);
  std::vector<mapping::edge_objects::TrackedObject> tracks;
  for (size_t i = 0; i < frames.size(); ++i) {
    auto ended = tracker.AddKeyframe(i + 1, frames[i].position, frames[i].yaw, frames[i].detections);
    tracks.insert(tracks.end(), ended.begin(), ended.end());
  }
  auto rest = tracker.Finish();
  tracks.insert(tracks.end(), rest.begin(), rest.end());
  std::vector<PlacedSighting> out;
  for (const mapping::edge_objects::TrackedObject& track : tracks) {
    if (!track.position) continue;
    std::map<uint32_t, int> votes;
    for (const auto& [keyframe, index] : track.members) {
      const SegmentFrame& frame = frames[keyframe - 1];
      if (index < frame.true_object_ids.size()) ++votes[frame.true_object_ids[index]];
    }
    uint32_t truth = 0;
    int most = 0;
    for (const auto& [id, n] : votes) {
      if (n > most) most = n, truth = id;
    }
    out.push_back({track.class_id, *track.position, truth});
  }
  return out;
}

}  // namespace placegraph::eval
