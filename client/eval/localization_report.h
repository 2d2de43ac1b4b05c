// How placegraph-eval localize shows its figures: one plan's lines for a person and its JSON
// members, and the figures pooled over a set of plans.
#ifndef PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_REPORT_H_
#define PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_REPORT_H_

#include <ostream>
#include <string>

#include "client/cli/json_writer.h"
#include "client/eval/localization_evaluation.h"

namespace placegraph::eval {

// Members of the open JSON object: sequences, top1, top3 (fractions of all sequences),
// median_margin, top1_with_counterpart, unmatched_node, no_map_edge, errors.
void WriteLocalizationFigures(const LocalizationFigures& figures, cli::JsonWriter& json);

// Members for one plan: plan, the figures on the map, "oracle": {figures on the true graph},
// the junction map's (WriteJunctionMapFields), map_edges, map_objects, graph_nodes, graph_edges,
// true_objects_on_edges, and "sensed": {nodes, node_type_error, nodes_untyped, objects_reported,
// objects_spurious, median_d_n_error_m, median_length_error_m, median_turn_error_deg}.
void WriteLocalizationEvaluation(const LocalizationEvaluation& evaluation, cli::JsonWriter& json);

// "office_a: top-1 0.94, top-3 0.98 ... ", the oracle's line, the map's and the sensors' errors.
void PrintLocalizationEvaluation(const LocalizationEvaluation& evaluation, std::ostream& out);

// "top-1 0.940, top-3 0.985, median margin 0.12 (200 sequences, 3 without counterpart)".
std::string FiguresLine(const LocalizationFigures& figures);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_REPORT_H_
