// What each edge costs a route by `--cost localizable` (issue 21): its length, raised where a
// robot could not tell from W (Eq. 3) where it is: corridors by their separation, place edges fully.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ROUTING_LOCALIZABLE_COST_H_
#define PLACEGRAPH_SERVICE_MAPPING_ROUTING_LOCALIZABLE_COST_H_

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "service/mapping/routing/route_graph.h"

namespace placegraph::mapping::routing {

// Per edge index of `graph`: a corridor (an id in `separations`, s in [0, 1]) costs
// length × (1 + κ (1 − s)); a junction's membership link to its place costs its length (it adds
// no corridor to be lost on); any other edge, which the junction layer does not see, costs
// length × (1 + κ). `kappa` is RouteOptions::localizability_weight.
std::vector<double> LocalizableEdgeCosts(const RouteGraph& graph, const std::unordered_map<uint64_t, double>& separations,
                                         double kappa);

}  // namespace placegraph::mapping::routing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ROUTING_LOCALIZABLE_COST_H_
