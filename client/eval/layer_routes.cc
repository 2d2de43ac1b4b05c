#include "client/eval/layer_routes.h"

#include "service/mapping/localization/edge_localizability.h"
#include "service/mapping/localization/path_localizer.h"
#include "service/mapping/routing/localizable_cost.h"

namespace placegraph::eval {

namespace routing = mapping::routing;

LayerRoutePlanner::LayerRoutePlanner(const LocalizationLayer& layer, double kappa,
                                     const mapping::localization::PathLocalizerOptions& localizer) {
  for (const core::JunctionInfo& j : layer.junctions) {
    graph_.UpsertJunction(j.junction_id, j.type, Eigen::Vector2d(j.x, j.y), 0);
  }
  for (const core::CorridorEdgeInfo& e : layer.edges) {
    routing::EdgeUpdate update;
    update.id = e.edge_id;
    update.from = {core::NodeKind::kJunction, e.from_id};
    update.to = {core::NodeKind::kJunction, e.to_id};
    update.length_m = e.length_m;
    graph_.UpsertEdge(update);
  }
  graph_.Compact();
  const auto map = mapping::localization::BuildLocalizationMap(layer.junctions, layer.edges, layer.objects);
  separations_ = mapping::localization::EdgeSeparations(*map, localizer);
  localizable_costs_ = routing::LocalizableEdgeCosts(graph_, separations_, kappa);
}

std::optional<LayerRoute> LayerRoutePlanner::Find(uint64_t from_junction, uint64_t to_junction, core::RouteCost cost) {
  const auto from = graph_.IndexOf({core::NodeKind::kJunction, from_junction});
  const auto to = graph_.IndexOf({core::NodeKind::kJunction, to_junction});
  if (!from || !to) return std::nullopt;
  routing::SearchQuery query;
  query.source = *from;
  query.goals = {*to};
  if (cost == core::RouteCost::kLocalizable) {
    query.algorithm = routing::SearchAlgorithm::kDijkstra;
    query.edge_costs = &localizable_costs_;
  }
  const std::optional<routing::SearchPath> path = search_.Find(graph_, query);
  if (!path) return std::nullopt;
  LayerRoute route;
  route.length_m = path->length_m;
  for (const uint32_t n : path->nodes) route.junction_ids.push_back(graph_.nodes()[n].ref.id);
  for (const uint32_t e : path->edges) route.edge_ids.push_back(graph_.edges()[e].id);
  return route;
}

}  // namespace placegraph::eval
