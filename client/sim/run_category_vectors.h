// What a simulated fleet's scene classifier says of each keyframe: a vector around the true room's
// category (DrawCategoryVector), one per keyframe in a room whose category the map lists.
// placegraph-sim --category-vectors publishes them; placegraph-eval categories --via-daemon scores them.
#ifndef PLACEGRAPH_CLIENT_SIM_RUN_CATEGORY_VECTORS_H_
#define PLACEGRAPH_CLIENT_SIM_RUN_CATEGORY_VECTORS_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "client/sim/category_vectors.h"
#include "client/sim/simulation_run.h"
#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"

namespace placegraph::sim {

struct RunCategoryVectors {
  std::map<core::KeyframeRef, core::CategoryVector> vectors;  // by keyframe
  std::map<core::KeyframeRef, size_t> truth;                  // the true category's index in the list
};

// `names`: the map's category list. The same run, names, options and seed give the same vectors.
// INVALID_ARGUMENT when the options do not validate for the list.
Result<RunCategoryVectors> DrawRunCategoryVectors(const SimulationRun& run, const std::vector<std::string>& names,
                                                  const CategoryVectorOptions& options, uint64_t seed);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_RUN_CATEGORY_VECTORS_H_
