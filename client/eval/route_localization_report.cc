#include "client/eval/route_localization_report.h"

#include <cstdio>

namespace placegraph::eval {
namespace {

void WriteCost(const char* name, const CostFigures& f, cli::JsonWriter& json) {
  json.Key(name).BeginObject();
  json.Field("routes", static_cast<uint64_t>(f.routes)).Field("queries", static_cast<uint64_t>(f.queries));
  json.Field("localized", static_cast<uint64_t>(f.localized)).Field("localized_fraction", f.localized_fraction());
  json.Field("length_m", f.length_m);
  json.EndObject();
}

}  // namespace

std::string RouteFiguresLine(const RouteFigures& f) {
  const PairedDifference gain = f.per_route_gain();
  char line[400];
  std::snprintf(line, sizeof line,
                "length %.3f of %zu queries (%.0f m), localizable %.3f of %zu (%.0f m, %+.1f %%), per route %+.3f +- %.3f; "
                "%zu of %zu routed pairs differ (%zu pairs: %zu no route, %zu no counterpart)",
                f.length.localized_fraction(), f.length.queries, f.length.length_m, f.localizable.localized_fraction(),
                f.localizable.queries, f.localizable.length_m, 100.0 * f.length_overhead(), gain.mean,
                gain.standard_error, f.differing, f.length.routes, f.pairs, f.no_route, f.no_counterpart);
  return line;
}

void WriteRouteFigures(const char* name, const RouteFigures& f, cli::JsonWriter& json) {
  json.Key(name).BeginObject();
  json.Field("pairs", static_cast<uint64_t>(f.pairs)).Field("no_route", static_cast<uint64_t>(f.no_route));
  json.Field("no_counterpart", static_cast<uint64_t>(f.no_counterpart));
  json.Field("differing", static_cast<uint64_t>(f.differing));
  WriteCost("length", f.length, json);
  WriteCost("localizable", f.localizable, json);
  json.Field("length_overhead", f.length_overhead());
  const PairedDifference gain = f.per_route_gain();
  json.Key("per_route_gain").BeginObject();
  json.Field("mean", gain.mean).Field("standard_error", gain.standard_error).Field("routes", gain.n);
  json.EndObject();
  json.EndObject();
}

void WriteRouteLocalization(const RouteLocalizationEvaluation& e, bool fleet_map, cli::JsonWriter& json) {
  json.Field("plan", e.plan).Field("graph_nodes", static_cast<uint64_t>(e.graph_nodes));
  json.Field("graph_edges", static_cast<uint64_t>(e.graph_edges));
  WriteRouteFigures("oracle", e.oracle, json);
  if (!fleet_map) return;
  json.Field("map_junctions", static_cast<uint64_t>(e.map_junctions)).Field("map_edges", static_cast<uint64_t>(e.map_edges));
  json.Field("map_precision", e.map_precision).Field("map_recall", e.map_recall);
  WriteRouteFigures("fleet_map", e.fleet_map, json);
}

void PrintRouteLocalization(const RouteLocalizationEvaluation& e, bool fleet_map, std::ostream& out) {
  out << e.plan << ": true graph " << e.graph_nodes << " junctions, " << e.graph_edges << " edges\n"
      << "  on the true graph: " << RouteFiguresLine(e.oracle) << "\n";
  if (!fleet_map) return;
  char map[160];
  std::snprintf(map, sizeof map, "  on the fleet's map (%zu junctions, %zu edges, precision %.2f, recall %.2f): ",
                e.map_junctions, e.map_edges, e.map_precision, e.map_recall);
  out << map << RouteFiguresLine(e.fleet_map) << "\n";
}

}  // namespace placegraph::eval
