// How placegraph-eval obtains a place segmenter for one run, with one part switched off for an
// ablation. main() binds it to the mapping library; the commands call it once per run.
#ifndef PLACEGRAPH_CLIENT_EVAL_SEGMENTER_FACTORY_H_
#define PLACEGRAPH_CLIENT_EVAL_SEGMENTER_FACTORY_H_

#include <functional>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "service/core/status.h"
#include "service/mapping/place_segmenter_interface.h"

namespace placegraph::eval {

// The part of 360ST-Mapping a run goes without (the paper's ablation table).
enum class Ablation { kNone = 0, kObjects, kCovisibility, kMerge };

// "none", "objects", "covisibility", "merge": the --ablate values.
std::string_view AblationName(Ablation ablation);
std::optional<Ablation> ParseAblation(std::string_view name);
std::vector<std::string> AblationNames();

// A fresh segmenter for one run, or the error that prevents it (invalid options, ...).
using SegmenterFactory =
    std::function<Result<std::unique_ptr<mapping::PlaceSegmenterInterface>>(Ablation ablation)>;

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_SEGMENTER_FACTORY_H_
