// The flags every placegraph-eval command that simulates shares (robots, seeds, ablation, plan
// resolution, output form), declared and read in one place. The places and all commands use it.
#ifndef PLACEGRAPH_CLIENT_EVAL_RUN_FLAGS_H_
#define PLACEGRAPH_CLIENT_EVAL_RUN_FLAGS_H_

#include <filesystem>
#include <string>

#include "client/cli/flags.h"
#include "client/eval/place_evaluation.h"
#include "service/core/status.h"

namespace placegraph::eval {

// --robots N, --seed S, --repeat K, --ablate, --resolution M, --json, --help.
void DefineRunFlags(cli::Flags& flags);

// Copies those flags into `options` (not the plan files). INVALID_ARGUMENT for a resolution
// that is not a number > 0.
Status ReadRunFlags(const cli::Flags& flags, PlaceEvaluationOptions& options);

// A --resolution value: a number of metres > 0, else INVALID_ARGUMENT quoting it.
Result<double> ParseResolution(const std::string& text);

// The benchmark plans: $PLACEGRAPH_SHARED_DIR/data/floorplans, else ../shared/data/floorplans
// from the working folder when it exists, else the source tree's ../shared/data/floorplans.
std::filesystem::path DefaultFloorplansDir();

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_RUN_FLAGS_H_
