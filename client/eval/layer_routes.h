// Routes over a localization layer's junctions and corridor edges, found the way the daemon's route
// handler finds them: RouteSearch by length, or by `--cost localizable` (EdgeSeparations, then
// LocalizableEdgeCosts with κ). placegraph-eval routes plans both on the true graph and the fleet's map.
#ifndef PLACEGRAPH_CLIENT_EVAL_LAYER_ROUTES_H_
#define PLACEGRAPH_CLIENT_EVAL_LAYER_ROUTES_H_

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "client/eval/localization_layer.h"
#include "service/core/queries.h"
#include "service/mapping/localization/path_localizer_options.h"
#include "service/mapping/routing/route_graph.h"
#include "service/mapping/routing/route_search.h"

namespace placegraph::eval {

struct LayerRoute {
  std::vector<uint64_t> junction_ids;  // start first, goal last
  std::vector<uint64_t> edge_ids;      // edge_ids[i] joins junction_ids[i] and [i + 1] (the layer's ids)
  double length_m = 0;
};

class LayerRoutePlanner {
 public:
  // Separations are computed once here (one one-step localization per corridor direction).
  // `kappa` is κ of localizable_cost.h (RouteOptions::localizability_weight).
  LayerRoutePlanner(const LocalizationLayer& layer, double kappa,
                    const mapping::localization::PathLocalizerOptions& localizer = {});

  // The cheapest route by `cost` (kLength or kLocalizable; kTime is taken as length); nullopt when
  // an end is no junction of the layer or no route joins them.
  std::optional<LayerRoute> Find(uint64_t from_junction, uint64_t to_junction, core::RouteCost cost);

  const std::unordered_map<uint64_t, double>& separations() const { return separations_; }

 private:
  mapping::routing::RouteGraph graph_;
  mapping::routing::RouteSearch search_;
  std::unordered_map<uint64_t, double> separations_;
  std::vector<double> localizable_costs_;  // per edge index of graph_
};

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_LAYER_ROUTES_H_
