// The junction map of a simulated fleet built in-process, as placegraphd's mapping worker builds
// it (the sample sequencer's order, the place segmenter, the junction layer with the corridor
// admission), and why each true junction it lacks is missing: `placegraph-eval junctions --in-process`.
#ifndef PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_IN_PROCESS_H_
#define PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_IN_PROCESS_H_

#include <filesystem>

#include "client/eval/junction_map_evaluation.h"
#include "client/sim/world.h"
#include "service/core/status.h"
#include "service/mapping/junction_layer/junction_layer_options.h"

namespace placegraph::eval {

// Simulates the fleet (options.run) in `world`, maps it in-process with the layer options and the
// classifier of `model`, scores as EvaluateJunctionMap does. Errors: the options', the simulator's,
// the classifier's.
// evaluation.misses says why each missed true junction is missing.
Result<JunctionMapEvaluation> MapJunctionsInProcess(const sim::World& world, const JunctionMapEvaluationOptions& options,
                                                   const mapping::junction_layer::JunctionLayerOptions& layer,
                                                   const std::filesystem::path& model);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_JUNCTION_MAP_IN_PROCESS_H_
