// Ranks the paths of a map's junction layer a robot may just have travelled, by the evaluation
// function W of topological-localization-edge-weights (Eq. 1-5), best first, by bounded search.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_LOCALIZER_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_LOCALIZER_H_

#include <memory>
#include <vector>

#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::mapping::localization {

// A map's junction layer, indexed for localization: junctions, the corridor edges in both
// travel directions with their exit headings, and the objects on each edge. Built once per map
// (the daemon's localize handler keeps one and rebuilds it when the layer changes).
class LocalizationMap;

// Builds the map from the stored layer. Edges naming a junction not listed are dropped.
std::shared_ptr<const LocalizationMap> BuildLocalizationMap(const std::vector<core::JunctionInfo>& junctions,
                                                            const std::vector<core::CorridorEdgeInfo>& edges,
                                                            const std::vector<core::EdgeObject>& objects);

// Junctions and corridor edges the map holds (for the handler's "no junction layer" answer).
size_t JunctionCount(const LocalizationMap& map);

struct PathLocalizerOptions;  // path_localizer_options.h: γ1, γ2, f_i, the ±10° turn gate, k, P

// Answers one request on one map: the hypotheses best first, or error kEmptyPath, kBadValue
// (NaN, negative length, unknown type), kTooLong (more steps than the options allow).
// map_id/robot_id are not looked at (the handler resolves the map).
core::LocalizeReply LocalizePath(const LocalizationMap& map, const core::LocalizeRequest& request,
                                 const PathLocalizerOptions& options);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_PATH_LOCALIZER_H_
