#include "client/eval/localization_report.h"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <vector>

namespace placegraph::eval {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double Ratio(size_t a, size_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }

// "by_shape": the figures per walk shape (edges driven, started inside or at a node): where the
// ambiguity lies (one partial edge into a node says little without objects).
void WriteByShape(const std::vector<SequenceOutcome>& outcomes, cli::JsonWriter& json) {
  json.Key("by_shape").BeginArray();
  for (const bool inside : {false, true}) {
    for (size_t edges = 1; edges <= 4; ++edges) {
      std::vector<SequenceOutcome> part;
      for (const SequenceOutcome& o : outcomes) {
        if (o.starts_inside == inside && o.edges == edges) part.push_back(o);
      }
      if (part.empty()) continue;
      json.BeginObject();
      json.Field("edges", static_cast<uint64_t>(edges)).Field("starts_inside", inside);
      WriteLocalizationFigures(Summarize(part), json);
      json.EndObject();
    }
  }
  json.EndArray();
}

}  // namespace

void WriteLocalizationFigures(const LocalizationFigures& f, cli::JsonWriter& json) {
  json.Field("sequences", static_cast<uint64_t>(f.sequences))
      .Field("top1", f.top1_fraction())
      .Field("top3", f.top3_fraction())
      .Field("median_margin", f.median_margin())
      .Field("top1_with_counterpart", f.top1_with_counterpart())
      .Field("unmatched_node", static_cast<uint64_t>(f.unmatched_node))
      .Field("no_map_edge", static_cast<uint64_t>(f.no_map_edge))
      .Field("errors", static_cast<uint64_t>(f.errors));
}

void WriteLocalizationEvaluation(const LocalizationEvaluation& e, cli::JsonWriter& json) {
  json.Field("plan", e.plan);
  WriteLocalizationFigures(e.on_map, json);
  if (e.on_truth.sequences > 0) {
    json.Key("oracle").BeginObject();
    WriteLocalizationFigures(e.on_truth, json);
    WriteByShape(e.oracle_outcomes, json);
    json.EndObject();
  }
  WriteJunctionMapFields(e.map, json);
  json.Field("map_edges", static_cast<uint64_t>(e.map_edges))
      .Field("map_objects", static_cast<uint64_t>(e.map_objects))
      .Field("graph_nodes", static_cast<uint64_t>(e.graph_nodes))
      .Field("graph_edges", static_cast<uint64_t>(e.graph_edges))
      .Field("true_objects_on_edges", static_cast<uint64_t>(e.true_objects_on_edges));
  WriteByShape(e.outcomes, json);
  const SequenceDiagnostics& d = e.sensed;
  json.Key("sensed").BeginObject();
  json.Field("nodes", static_cast<uint64_t>(d.nodes))
      .Field("node_type_error", Ratio(d.nodes_mistyped, d.nodes))
      .Field("nodes_untyped", static_cast<uint64_t>(d.nodes_untyped))
      .Field("nodes_passed_undetected", static_cast<uint64_t>(d.nodes_passed_undetected))
      .Field("objects_reported", static_cast<uint64_t>(d.objects_reported))
      .Field("objects_spurious", static_cast<uint64_t>(d.objects_spurious))
      .Field("median_d_n_error_m", Median(d.d_n_errors_m))
      .Field("median_length_error_m", Median(d.length_errors_m))
      .Field("median_turn_error_deg", Median(d.turn_errors_rad) * 180.0 / std::numbers::pi);
  json.EndObject();
}

std::string FiguresLine(const LocalizationFigures& f) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "top-1 %.3f, top-3 %.3f, median margin %.3f (%zu sequences; %zu without counterpart in the map: "
                "%zu unmatched junction, %zu missing edge; top-1 %.3f of those with one; %zu errors)",
                f.top1_fraction(), f.top3_fraction(), f.median_margin(), f.sequences, f.unmatched_node + f.no_map_edge,
                f.unmatched_node, f.no_map_edge, f.top1_with_counterpart(), f.errors);
  return line;
}

void PrintLocalizationEvaluation(const LocalizationEvaluation& e, std::ostream& out) {
  out << e.plan << " on the fleet's map: " << FiguresLine(e.on_map) << "\n";
  if (e.on_truth.sequences > 0) out << "  on the true graph (oracle): " << FiguresLine(e.on_truth) << "\n";
  out << "  map: " << e.map.built.size() << " junctions, " << e.map_edges << " corridor edges, " << e.map_objects
      << " edge objects; true graph: " << e.graph_nodes << " junctions, " << e.graph_edges << " edges, "
      << e.true_objects_on_edges << " objects by its edges\n  ";
  PrintJunctionMap(e.map, out);
  const SequenceDiagnostics& d = e.sensed;
  char line[320];
  std::snprintf(line, sizeof(line),
                "  sensed: %zu node types, %.3f wrong (%zu all-NONE, %zu of them passed); %zu objects reported, %zu spurious; median "
                "|d_n| error %.2f m, length error %.2f m, turn error %.1f deg\n",
                d.nodes, Ratio(d.nodes_mistyped, d.nodes), d.nodes_untyped, d.nodes_passed_undetected, d.objects_reported, d.objects_spurious,
                Median(d.d_n_errors_m), Median(d.length_errors_m), Median(d.turn_errors_rad) * 180.0 / std::numbers::pi);
  out << line;
}

}  // namespace placegraph::eval
