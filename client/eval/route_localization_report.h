// How placegraph-eval routes shows its figures: a line per plan and set for a person, and the
// members of its JSON line (README "Routes" reads them).
#ifndef PLACEGRAPH_CLIENT_EVAL_ROUTE_LOCALIZATION_REPORT_H_
#define PLACEGRAPH_CLIENT_EVAL_ROUTE_LOCALIZATION_REPORT_H_

#include <ostream>
#include <string>

#include "client/cli/json_writer.h"
#include "client/eval/route_localization.h"

namespace placegraph::eval {

// "length 0.61 of 210 queries (812 m), localizable 0.70 of 230 (870 m, +7.1 %), per route +0.020 +- 0.010; 12 of 40
// routed pairs differ (...)".
std::string RouteFiguresLine(const RouteFigures& figures);

// {pairs, no_route, no_counterpart, differing, length: {routes, queries, localized,
// localized_fraction, length_m}, localizable: {...}, length_overhead, per_route_gain: {mean, standard_error,
// routes}} as `name` of the open object.
void WriteRouteFigures(const char* name, const RouteFigures& figures, cli::JsonWriter& json);

// plan, graph_nodes, graph_edges, oracle and, with the fleet's map, map_junctions, map_edges,
// map_precision, map_recall, fleet_map: members of the open object.
void WriteRouteLocalization(const RouteLocalizationEvaluation& evaluation, bool fleet_map, cli::JsonWriter& json);

// Two or three lines: the plan, the oracle's figures, the fleet map's.
void PrintRouteLocalization(const RouteLocalizationEvaluation& evaluation, bool fleet_map, std::ostream& out);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_ROUTE_LOCALIZATION_REPORT_H_
