#include "service/mapping/place_segmenter_options.h"

namespace placegraph::mapping {

Status PlaceSegmenterOptions::Validate() const {
  switch (algorithm) {
    case SegmenterAlgorithm::kSt360:
      return st360.Validate();
  }
  return InvalidArgument("algorithm is unknown");
}

}  // namespace placegraph::mapping
