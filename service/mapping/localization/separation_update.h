// Edge separations (edge_localizability.h) of a map that changed, localizing again only the edges
// a change can reach. The localize handler calls it when the junction layer it serves changes.
#ifndef PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_SEPARATION_UPDATE_H_
#define PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_SEPARATION_UPDATE_H_

#include <cstdint>
#include <unordered_map>

#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/path_localizer_options.h"

namespace placegraph::mapping::localization {

// The separations of `now`, equal to EdgeSeparations(now, options), given `before` =
// EdgeSeparations(was, options). An edge's separation is a one-step localization of a clean
// traversal of it: it reads the edge itself (its end junctions' ids and types, its length, its
// objects both ways) and the candidates, the directed edges whose length passes the length gate
// of that traversal, each scored by its own end types, length and objects. So it can change only
// when the edge changed, or a changed edge (added, removed, or with other ends, types, length or
// objects) was or is a candidate: its old or new length passes the edge's gate. Only those are
// localized again; `localized` (optional) gets how many were.
std::unordered_map<uint64_t, double> UpdateEdgeSeparations(const LocalizationMap& was, const LocalizationMap& now,
                                                           const std::unordered_map<uint64_t, double>& before,
                                                           const PathLocalizerOptions& options,
                                                           size_t* localized = nullptr);

}  // namespace placegraph::mapping::localization

#endif  // PLACEGRAPH_SERVICE_MAPPING_LOCALIZATION_SEPARATION_UPDATE_H_
