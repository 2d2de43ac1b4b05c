// placegraph-eval routes' evaluation (issue 21): do robots following `--cost localizable` routes
// know where they are more often than on `--cost length` routes, and for how many more metres?
// Start/goal pairs are routed both ways, each route driven with the fleet's sensors and localized
// (top-1 of the localize query) after every edge, on the plan's true graph and on the fleet's map.
#ifndef PLACEGRAPH_CLIENT_EVAL_ROUTE_LOCALIZATION_H_
#define PLACEGRAPH_CLIENT_EVAL_ROUTE_LOCALIZATION_H_

#include <cstddef>
#include <string>
#include <vector>

#include "client/eval/localization_evaluation.h"
#include "client/eval/paired_difference.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct RouteLocalizationOptions {
  // The fleet and its daemon, the true graph, the sensors, objects and classifier model (its
  // sequences, walks other than spacing, and oracle flag are not read).
  LocalizationEvaluationOptions localization;
  int pairs = 40;          // start/goal pairs per plan, drawn from the seed
  int window_edges = 4;    // the query after edge k reports the last min(k, this) edges (issue 20's walks: 1-4)
  double kappa = 1.0;      // κ of localizable_cost.h, as the daemon's RouteOptions::localizability_weight
  bool fleet_map = true;   // also route and localize on the junction layer the fleet built through placegraphd

  RouteLocalizationOptions();
  // Names the broken rule: the localization options valid, pairs >= 1, window >= 1, κ >= 0.
  Status Validate() const;
};

// What the routes of one cost gave, summed over the pairs both costs routed.
struct CostFigures {
  size_t routes = 0;
  size_t queries = 0;    // one per edge driven
  size_t localized = 0;  // queries whose top-1 path is the one driven
  double length_m = 0;   // of the routes
  std::vector<double> route_fractions;  // per route (pair order): its share of queries localized
  double localized_fraction() const;
};

struct RouteFigures {
  size_t pairs = 0;           // drawn
  size_t no_route = 0;        // no route joins the pair on this layer
  size_t no_counterpart = 0;  // fleet map: an end without map junction, or a route edge with no true edge to drive
  size_t differing = 0;       // pairs routed both ways whose two routes differ
  CostFigures length, localizable;
  double length_overhead() const;  // localizable metres / length metres - 1 (0 when nothing routed)
  // Per routed pair, localizable's share localized minus length's: its mean and standard error
  // (pairs whose two routes are one count 0: the same drive, the same noise).
  PairedDifference per_route_gain() const;
};
void Add(RouteFigures& total, const RouteFigures& part);

struct RouteLocalizationEvaluation {
  std::string plan;
  size_t graph_nodes = 0, graph_edges = 0;  // the true corridor graph
  size_t map_junctions = 0, map_edges = 0;  // the fleet's layer (when fleet_map)
  double map_precision = 0, map_recall = 0;
  RouteFigures oracle;     // routed and localized on the true graph with its objects
  RouteFigures fleet_map;  // routed and localized on the fleet's layer, driven on the true graph
};

// Draws options.pairs pairs of true junctions from options.localization.map.run.seed, routes each
// by length and by localizability on the true graph (and on the fleet's layer, ends matched as the
// junction scorer matches them), drives both routes (MakeCorridorWalk, ObserveWalk's sensors) and
// localizes after each edge with the daemon's localizer. Errors: invalid options, the true graph's
// and the fleet's, the classifier's.
Result<RouteLocalizationEvaluation> EvaluateRouteLocalization(const sim::World& world,
                                                              const RouteLocalizationOptions& options);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_ROUTE_LOCALIZATION_H_
