// How placegraph-eval obtains a place segmenter for one run, with one part switched off for an
// ablation. main() binds it to the mapping library; the commands call it once per run.
#ifndef PLACEGRAPH_CLIENT_EVAL_SEGMENTER_FACTORY_H_
#define PLACEGRAPH_CLIENT_EVAL_SEGMENTER_FACTORY_H_

#include <functional>
#include <memory>

#include "service/core/status.h"
#include "service/mapping/place_segmenter_interface.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::eval {

// A fresh segmenter for one run with the part `ablation` names switched off (the paper's ablation
// table; the mapping library's enum and names, as placegraphd's --ablate), or the error that
// prevents it (invalid options, ...).
using SegmenterFactory =
    std::function<Result<std::unique_ptr<mapping::PlaceSegmenterInterface>>(mapping::st360::Ablation ablation)>;

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_SEGMENTER_FACTORY_H_
