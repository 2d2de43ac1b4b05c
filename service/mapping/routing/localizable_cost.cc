#include "service/mapping/routing/localizable_cost.h"

#include <algorithm>

#include "service/core/junction_graph.h"

namespace placegraph::mapping::routing {

std::vector<double> LocalizableEdgeCosts(const RouteGraph& graph, const std::unordered_map<uint64_t, double>& separations,
                                         double kappa) {
  std::vector<double> costs(graph.edges().size());
  for (size_t i = 0; i < costs.size(); ++i) {
    const RouteEdge& e = graph.edges()[i];
    double risk = 1.0;  // 1 − s: how far W is from telling this traversal apart
    if (auto it = separations.find(e.id); it != separations.end()) {
      risk = 1.0 - std::clamp(it->second, 0.0, 1.0);
    } else if (e.id >= core::kMembershipEdgeIdBase) {
      risk = 0.0;
    }
    costs[i] = e.length_m * (1.0 + kappa * risk);
  }
  return costs;
}

}  // namespace placegraph::mapping::routing
