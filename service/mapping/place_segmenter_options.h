// Which place segmentation algorithm a map uses and its parameters. The daemon's config and
// placegraph-eval fill it; CreatePlaceSegmenter reads it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_OPTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_OPTIONS_H_

#include "service/core/status.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping {

enum class SegmenterAlgorithm { kSt360 = 0 };

struct PlaceSegmenterOptions {
  SegmenterAlgorithm algorithm = SegmenterAlgorithm::kSt360;  // the only one so far
  st360::St360Options st360;  // used when algorithm is kSt360

  // The broken rule of the chosen algorithm's options.
  Status Validate() const;
};

}  // namespace placegraph::mapping

#endif  // PLACEGRAPH_SERVICE_MAPPING_PLACE_SEGMENTER_OPTIONS_H_
