#include "client/eval/default_segmenter.h"

#include "service/mapping/place_segmenter_factory.h"
#include "service/mapping/place_segmenter_options.h"

namespace placegraph::eval {
namespace {

mapping::st360::Ablation St360Ablation(Ablation ablation) {
  switch (ablation) {
    case Ablation::kObjects: return mapping::st360::Ablation::kNoObjects;
    case Ablation::kCovisibility: return mapping::st360::Ablation::kNoCovisibility;
    case Ablation::kMerge: return mapping::st360::Ablation::kNoMerging;
    case Ablation::kNone: break;
  }
  return mapping::st360::Ablation::kNone;
}

}  // namespace

Result<std::unique_ptr<mapping::PlaceSegmenterInterface>> CreateDefaultSegmenter(Ablation ablation) {
  mapping::PlaceSegmenterOptions options;
  options.st360 = mapping::st360::WithAblation(options.st360, St360Ablation(ablation));
  if (Status s = options.Validate(); !s.ok()) return s;
  return mapping::CreatePlaceSegmenter(options);
}

}  // namespace placegraph::eval
