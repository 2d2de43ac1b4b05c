// The mapping library's place segmenter (360ST-Mapping with its default options), bound to
// placegraph-eval's ablations. main() and the end-to-end tests use it as their SegmenterFactory.
#ifndef PLACEGRAPH_CLIENT_EVAL_DEFAULT_SEGMENTER_H_
#define PLACEGRAPH_CLIENT_EVAL_DEFAULT_SEGMENTER_H_

#include <memory>

#include "client/eval/segmenter_factory.h"
#include "service/core/status.h"
#include "service/mapping/place_segmenter_interface.h"

namespace placegraph::eval {

// A fresh 360ST segmenter (mapping::CreatePlaceSegmenter, default options) with `ablation`'s part
// switched off. Errors: the options' Validate() (INVALID_ARGUMENT naming the broken rule).
Result<std::unique_ptr<mapping::PlaceSegmenterInterface>> CreateDefaultSegmenter(mapping::st360::Ablation ablation);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_DEFAULT_SEGMENTER_H_
