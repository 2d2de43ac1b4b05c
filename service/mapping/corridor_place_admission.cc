#include "service/mapping/corridor_place_admission.h"

#include <optional>
#include <utility>

namespace placegraph::mapping {

std::function<bool(const core::KeyframeRef& keyframe)> CorridorPlaceAdmission(const PlaceSegmenterInterface& segmenter,
                                                                              PlaceCategoryOf category) {
  // The classifier reads a room's walls as END and L as readily as a corridor's: only a corridor
  // place admits (re-asked at each observation, so one whose corridor place is still short waits).
  return [&segmenter, category = std::move(category)](const core::KeyframeRef& keyframe) {
    const std::optional<uint64_t> place = segmenter.PlaceOf(keyframe);
    if (!place) return false;
    auto it = segmenter.places().find(*place);
    return it != segmenter.places().end() && category(it->second) == "corridor";
  };
}

}  // namespace placegraph::mapping
