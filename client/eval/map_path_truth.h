// The truth of a localization sequence in the map's terms: each true junction's map junction (as
// the junction-map scorer matches them) and so the map junction ids of the path driven.
#ifndef PLACEGRAPH_CLIENT_EVAL_MAP_PATH_TRUTH_H_
#define PLACEGRAPH_CLIENT_EVAL_MAP_PATH_TRUTH_H_

#include <cstdint>
#include <string_view>
#include <vector>

#include "client/eval/corridor_walk.h"
#include "client/eval/junction_map_scorer.h"
#include "client/eval/localization_layer.h"
#include "client/eval/true_corridor_graph.h"
#include "service/core/status.h"

namespace placegraph::eval {

// Per true node, the map junction standing for it (ScoreJunctionMap's one-to-one nearest-first
// matching within the radius, types aside), or 0 when none does. The scorer's errors.
Result<std::vector<uint64_t>> MapJunctionsOfNodes(const TrueCorridorGraph& graph, const LocalizationLayer& layer,
                                                  const JunctionMapScorerOptions& scorer);

enum class PathCounterpart { kFound, kUnmatchedNode, kNoMapEdge };
std::string_view PathCounterpartName(PathCounterpart c);  // "found", "unmatched_node", "no_map_edge"

struct MapPath {
  PathCounterpart counterpart = PathCounterpart::kFound;
  std::vector<uint64_t> junction_ids;  // the walk's nodes' map junctions, in travel order (α_0 first when it started inside)
};

// The walk in map junctions: kUnmatchedNode when a node has no map junction, kNoMapEdge when two
// consecutive ones have no corridor edge between them in the layer.
MapPath MapPathOf(const CorridorWalk& walk, const std::vector<uint64_t>& map_junction_of_node,
                  const LocalizationLayer& layer);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_MAP_PATH_TRUTH_H_
