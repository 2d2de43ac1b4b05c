// Runs the mapping library on a run in-process, no DDS: every sample in the fleet's order, then
// the deferred culling. placegraph-eval's default path; the daemon path must score the same.
#ifndef PLACEGRAPH_CLIENT_EVAL_OFFLINE_MAPPING_H_
#define PLACEGRAPH_CLIENT_EVAL_OFFLINE_MAPPING_H_

#include <map>

#include "client/eval/eval_run.h"
#include "client/eval/mapped_run.h"
#include "service/core/place_graph.h"
#include "service/mapping/place_segmenter_interface.h"

namespace placegraph::eval {

// Feeds `run` to `segmenter` (fresh, used by nobody else), calls Flush(), and reads the live
// place of every keyframe and the edges between live places.
MappedRun MapOffline(const EvalRun& run, mapping::PlaceSegmenterInterface& segmenter);

// The live place `place_id` ended in, following merged_into (itself when unknown or live).
uint64_t LivePlace(const std::map<uint64_t, core::Place>& places, uint64_t place_id);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_OFFLINE_MAPPING_H_
