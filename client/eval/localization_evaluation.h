// placegraph-eval localize's evaluation: a fleet maps a building through a real placegraphd, then
// fresh simulated sequences are localized on the junction layer it kept (and on the building's
// true graph, the oracle), scored against the path driven: top-1, top-3, the margin of W.
#ifndef PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_EVALUATION_H_
#define PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_EVALUATION_H_

#include <cstddef>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "client/eval/corridor_walk.h"
#include "client/eval/junction_map_evaluation.h"
#include "client/eval/localization_layer.h"
#include "client/eval/localization_sequence.h"
#include "client/eval/map_path_truth.h"
#include "client/eval/true_corridor_graph.h"
#include "client/sim/world.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::eval {

// A localizer over one layer, built once per layer and asked once per sequence.
using Localizer = std::function<core::LocalizeReply(const core::LocalizeRequest&)>;
using LocalizerFactory = std::function<Result<Localizer>(const LocalizationLayer&)>;

struct LocalizationEvaluationOptions {
  JunctionMapEvaluationOptions map;        // the fleet (3 robots, realistic SLAM) and its placegraphd
  TrueCorridorGraphOptions graph;          // the building's true corridor graph
  CorridorWalkOptions walks;               // 1-4 edges, half of them started inside an edge
  SequenceObservationOptions observation;  // 30 % objects missed, 10 % false positives
  int sequences = 200;                     // per plan (issue 20's target count)
  uint32_t hypotheses = 20;                // top-k asked; the margin needs the true path among them
  std::filesystem::path model;             // junction classifier (default: the shipped model)
  bool oracle = true;                      // also localize every sequence on the true graph
  std::string map_id = "localize";
  std::ostream* trace = nullptr;           // when set: one line per sequence (report, truth, top 3) on the true graph

  LocalizationEvaluationOptions();
  // Names the broken rule: each part valid, sequences >= 1, hypotheses >= 3.
  Status Validate() const;
};

// One sequence localized on one layer.
struct SequenceOutcome {
  PathCounterpart counterpart = PathCounterpart::kFound;
  int rank = -1;               // of the true path among the hypotheses; -1: not among them
  double true_weight = 0;      // W of the true path (0 when not among them)
  double best_wrong_weight = 0;  // W of the best other path (0 when there is none)
  bool error = false;          // the localizer answered an error
  size_t edges = 0;
  bool starts_inside = false;
};

// The rank of `truth` among `reply`'s hypotheses and the weights around it.
SequenceOutcome ScoreReply(const core::LocalizeReply& reply, const MapPath& truth);

struct LocalizationFigures {
  size_t sequences = 0;
  size_t top1 = 0, top3 = 0;
  size_t unmatched_node = 0, no_map_edge = 0;  // no counterpart in the map: failures, counted apart
  size_t errors = 0;                           // the localizer answered an error
  std::vector<double> margins;                 // W(true) - W(best wrong), per sequence with a counterpart
  double top1_fraction() const;
  double top3_fraction() const;
  double top1_with_counterpart() const;        // top1 among sequences whose path the map has
  double median_margin() const;                // 0 when none
};
LocalizationFigures Summarize(const std::vector<SequenceOutcome>& outcomes);
void Add(LocalizationFigures& total, const LocalizationFigures& part);

struct LocalizationEvaluation {
  std::string plan;
  JunctionMapEvaluation map;      // the junction map the fleet built, scored
  size_t map_edges = 0, map_objects = 0;
  size_t graph_nodes = 0, graph_edges = 0, true_objects_on_edges = 0;
  LocalizationFigures on_map;     // localized on the daemon's layer
  LocalizationFigures on_truth;   // localized on the true graph (when oracle)
  SequenceDiagnostics sensed;     // pooled over the sequences: how far the reports were off
  std::vector<SequenceOutcome> outcomes;         // on the map, per sequence
  std::vector<SequenceOutcome> oracle_outcomes;  // on the true graph, per sequence
};

// Maps `world` through placegraphd (EvaluateJunctionMap's fleet and scoring), reads its layer
// (ReadDaemonLocalizationLayer), draws options.sequences walks on the true corridor graph from
// options.map.run.seed, observes each (ObserveWalk, the fleet's sensors and objects) and localizes
// it with the localizer `make` builds on the layer, and on the true layer when options.oracle.
// Errors: invalid options, FAILED_PRECONDITION when the true graph has no edge (before any
// mapping), the junction-map evaluation's, the classifier's, `make`'s.
Result<LocalizationEvaluation> EvaluateLocalization(const sim::World& world, const LocalizationEvaluationOptions& options,
                                                    const LocalizerFactory& make);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_EVALUATION_H_
