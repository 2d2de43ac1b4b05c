// How well a robot knows where it is after travelling one corridor edge: the margin by which the
// evaluation function W (Eq. 3) ranks a clean traversal of that edge above the best other path.
// Routes by `--cost localizable` charge an edge more the smaller this margin is (issue 21).
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_LOCALIZABILITY_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_LOCALIZABILITY_H_

#include <cstdint>
#include <unordered_map>

#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/path_localizer_options.h"

namespace placegraph::mapping::localization {

// The separation of one directed traversal: (W_true − W_best_other) / W_true, in [0, 1]; 0 when
// another path scores at least as high (a robot could not tell them apart), 1 when none fits.
double TraversalSeparation(const LocalizationMap& map, uint32_t directed_edge, const PathLocalizerOptions& options);

// Per corridor edge (CorridorEdgeInfo::edge_id): the lower separation of its two directions, as
// a route may use either. Costs one one-step localization per direction.
std::unordered_map<uint64_t, double> EdgeSeparations(const LocalizationMap& map, const PathLocalizerOptions& options);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_EDGE_LOCALIZABILITY_H_
