#include "client/eval/default_segmenter.h"

namespace placegraph::eval {

Result<std::unique_ptr<mapping::PlaceSegmenterInterface>> CreateDefaultSegmenter(Ablation ablation) {
  return FailedPrecondition("this build has no place segmenter yet (service/mapping)");
}

}  // namespace placegraph::eval
