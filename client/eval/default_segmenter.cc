#include "client/eval/default_segmenter.h"

#include "service/mapping/place_segmenter_factory.h"
#include "service/mapping/place_segmenter_options.h"

namespace placegraph::eval {

Result<std::unique_ptr<mapping::PlaceSegmenterInterface>> CreateDefaultSegmenter(mapping::st360::Ablation ablation) {
  mapping::PlaceSegmenterOptions options;
  options.ablation = ablation;
  if (Status s = options.Validate(); !s.ok()) return s;
  return mapping::CreatePlaceSegmenter(options);
}

}  // namespace placegraph::eval
