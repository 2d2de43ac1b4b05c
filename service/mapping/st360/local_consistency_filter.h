// Local consistency filtering (360ST §III-F 1): the keyframes around a new keyframe that share
// enough landmarks with it (vital frames) vote on the place it belongs to. The segmenter feeds it
// every placed keyframe and joins the places the vote corrects.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_LOCAL_CONSISTENCY_FILTER_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_LOCAL_CONSISTENCY_FILTER_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "service/mapping/st360/keyframe_grid.h"
#include "service/mapping/st360/keyframe_store.h"
#include "service/mapping/st360/place_graph_builder.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class LocalConsistencyFilter {
 public:
  explicit LocalConsistencyFilter(const LocalConsistencyOptions& options);

  // Remembers a placed, valid keyframe of any robot as a possible surrounding frame.
  // Returns the keyframe a full cell let go, if any.
  std::optional<uint32_t> Add(uint32_t seq, const Eigen::Vector2d& position);

  // Up to max_neighbours remembered keyframes within `radius` of keyframe `seq`, nearest first,
  // without `seq` itself and those for which `skip` is true.
  std::vector<uint32_t> Surrounding(uint32_t seq, const KeyframeStore& store, double radius,
                                    const std::function<bool(uint32_t)>& skip) const;

  struct Vote {
    uint64_t place = 0;    // the mode of the vital frames' live places (ties to the lower id)
    int votes = 0;         // vital frames in it
    int vital_frames = 0;  // all vital frames
    int current_votes = 0;  // vital frames in `current_place`
  };
  // The vote around keyframe `seq`: the up to max_neighbours nearest remembered keyframes within
  // neighbour_radius_m for which `skip` is false (and not `seq` itself); a vital frame has
  // R_Co >= t with it. nullopt when fewer than min_vital_frames are vital. `live` maps a stored
  // place to its live one; `current_place` is the keyframe's own live place. R_Co is divided by
  // `same_spot_ratio` (CovisibilityCalibration) before the comparison with t.
  std::optional<Vote> Poll(uint32_t seq, const KeyframeStore& store, const std::function<uint64_t(uint64_t)>& live,
                           uint64_t current_place, const std::function<bool(uint32_t)>& skip,
                           double same_spot_ratio = 1.0) const;

  // The live place keyframe `seq`'s live place joins after the vote around it, if any. None when
  // its place has more than max_place_keyframes, the vote (Poll) is not taken or names its place or
  // has no more votes in the mode than in its place, `separated` says a doorway lies between the
  // two, or its place is not the smaller one: a vote near a doorway must not dissolve a whole
  // corridor into the room beside it.
  std::optional<uint64_t> Correction(uint32_t seq, const KeyframeStore& store, const PlaceGraphBuilder& graph,
                                     const std::function<bool(uint32_t)>& skip,
                                     const std::function<bool(uint64_t, uint64_t)>& separated,
                                     double same_spot_ratio) const;

 private:
  LocalConsistencyOptions options_;
  KeyframeGrid grid_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_LOCAL_CONSISTENCY_FILTER_H_
