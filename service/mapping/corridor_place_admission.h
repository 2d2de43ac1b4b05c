// Where a junction may stand (DESIGN.md: a junction lies in a corridor): the one rule the
// daemon's mapping worker and placegraph-eval's in-process mapping give the junction layer.
#ifndef PLACEGRAPH_SERVICE_MAPPING_CORRIDOR_PLACE_ADMISSION_H_
#define PLACEGRAPH_SERVICE_MAPPING_CORRIDOR_PLACE_ADMISSION_H_

#include <functional>
#include <string>

#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"
#include "service/mapping/place_segmenter_interface.h"

namespace placegraph::mapping {

// A place's category as the caller stores it (the mapping worker: its own, else the guesser's).
using PlaceCategoryOf = std::function<std::string(const core::Place& place)>;

// Admits a junction candidate when the place of its keyframe (nearest observation) is a
// "corridor" by `category`; a keyframe without a place yet is refused (asked again later).
// `segmenter` must outlive the returned function.
std::function<bool(const core::KeyframeRef& keyframe)> CorridorPlaceAdmission(const PlaceSegmenterInterface& segmenter,
                                                                              PlaceCategoryOf category);

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_CORRIDOR_PLACE_ADMISSION_H_
