// Makes the place segmenter a map's options ask for. The daemon calls it once per map, and
// placegraph-eval once per run.
#ifndef PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_FACTORY_H_
#define PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_FACTORY_H_

#include <memory>

#include "service/mapping/place_segmenter_interface.h"
#include "service/mapping/place_segmenter_options.h"

namespace placegraph::mapping {

// A fresh segmenter with an empty graph. `options` must validate (asserted: check Validate()
// where the options are read).
std::unique_ptr<PlaceSegmenterInterface> CreatePlaceSegmenter(const PlaceSegmenterOptions& options);

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_FACTORY_H_
