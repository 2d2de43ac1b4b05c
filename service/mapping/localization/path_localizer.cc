#include "service/mapping/localization/path_localizer.h"

#include <algorithm>

#include "service/mapping/localization/localization_map.h"
#include "service/mapping/localization/localize_request_validation.h"
#include "service/mapping/localization/observed_path.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/localization/path_search.h"
#include "service/mapping/localization/robot_position.h"

namespace placegraph::mapping::localization {

core::LocalizeReply LocalizePath(const LocalizationMap& map, const core::LocalizeRequest& request,
                                 const PathLocalizerOptions& options) {
  core::LocalizeReply reply;
  if (Status valid = options.Validate(); !valid.ok()) {
    reply.status = std::move(valid);
    reply.error = core::LocalizeError::kBadRequest;
    return reply;
  }
  RequestCheck check = ValidateLocalizeRequest(request, options);
  if (check.error != core::LocalizeError::kNone) {
    reply.status = std::move(check.status);
    reply.error = check.error;
    return reply;
  }
  const ObservedPath path = MakeObservedPath(request);
  const size_t k = request.max_hypotheses == 0 ? options.default_top_k : std::min(request.max_hypotheses, options.max_top_k);
  for (const RankedPath& ranked : SearchBestPaths(map, path, k, options)) {
    core::PathHypothesis h;
    h.junction_ids = JunctionIds(map, ranked.edges);
    h.weight = ranked.weight;
    const RobotPosition at = EstimateRobotPosition(map, ranked.edges.back(), path.segments.back());
    h.edge_id = at.edge_id;
    h.along_m = at.along_m;
    h.x = at.x;
    h.y = at.y;
    reply.hypotheses.push_back(std::move(h));
  }
  return reply;
}

}  // namespace placegraph::mapping::localization
