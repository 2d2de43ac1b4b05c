// Folds a map's prior junction layer (forks imported from its grid) into the junctions robots
// observed online: a prior junction an observed one of the same type stands near is confirmed, one
// an observed junction of another type stands near is contradicted, the rest stay prior. The
// daemon's junctions handler calls it on every request, so the answer follows the robots at once.
#ifndef PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_PRIOR_MATCHING_H_
#define PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_PRIOR_MATCHING_H_

#include <vector>

#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::mapping::grid_forks {

struct PriorMatchOptions {
  double match_radius_m = 1.5;  // an observed junction this near a prior one is matched to it (the junction map's 1.5 m)

  // Names the broken rule: radius > 0.
  Status Validate() const;
};

struct MergedJunctionLayer {
  std::vector<core::JunctionInfo> junctions;  // observed ones by id, then the priors not confirmed
  std::vector<core::CorridorEdgeInfo> edges;  // observed edges, then the prior corridors
};

// One-to-one, nearest pairs first: same-type pairs within the radius first (the observed junction
// is listed as kConfirmed with matched_id the prior's id, and the prior is not listed twice), then
// other-type pairs among those left (the prior is listed as kContradicted with matched_id the
// observed junction's id). Unmatched priors are kPrior. Prior junction i is listed as
// core::kPriorIdBase + 1 + i, prior corridor i likewise, its ends re-pointed to the observed
// junction that confirmed them. Options must validate.
MergedJunctionLayer MergePriorLayer(const std::vector<core::JunctionInfo>& observed,
                                    const std::vector<core::CorridorEdgeInfo>& observed_edges,
                                    const std::vector<core::PriorJunction>& prior,
                                    const std::vector<core::PriorCorridor>& corridors,
                                    const PriorMatchOptions& options);

}  // namespace placegraph::mapping::grid_forks

#endif  // PLACEGRAPH_SERVICE_MAPPING_GRID_FORKS_PRIOR_MATCHING_H_
