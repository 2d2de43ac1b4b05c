#include "service/mapping/place_segmenter_factory.h"

#include <cassert>

#include "service/mapping/st360/st360_segmenter.h"

namespace placegraph::mapping {

std::unique_ptr<PlaceSegmenterInterface> CreatePlaceSegmenter(const PlaceSegmenterOptions& options) {
  assert(options.Validate().ok());
  switch (options.algorithm) {
    case SegmenterAlgorithm::kSt360:
      return std::make_unique<st360::St360Segmenter>(st360::WithAblation(options.st360, options.ablation));
  }
  return nullptr;
}

}  // namespace placegraph::mapping
