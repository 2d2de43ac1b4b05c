#include "client/eval/localization_evaluation.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <memory>
#include <optional>

#include "client/eval/fleet_layer.h"
#include "client/eval/junction_evaluation.h"
#include "client/sim/room_semantics.h"
#include "service/mapping/junctions/junction_classifier_factory.h"

namespace placegraph::eval {
namespace {

double Fraction(size_t a, size_t b) { return b == 0 ? 0.0 : static_cast<double>(a) / static_cast<double>(b); }

void Pool(SequenceDiagnostics& total, const SequenceDiagnostics& d) {
  total.nodes += d.nodes;
  total.nodes_mistyped += d.nodes_mistyped;
  total.nodes_untyped += d.nodes_untyped;
  total.nodes_passed_undetected += d.nodes_passed_undetected;
  total.objects_placed += d.objects_placed;
  total.objects_reported += d.objects_reported;
  total.objects_spurious += d.objects_spurious;
  total.d_n_errors_m.insert(total.d_n_errors_m.end(), d.d_n_errors_m.begin(), d.d_n_errors_m.end());
  total.length_errors_m.insert(total.length_errors_m.end(), d.length_errors_m.begin(), d.length_errors_m.end());
  total.turn_errors_rad.insert(total.turn_errors_rad.end(), d.turn_errors_rad.begin(), d.turn_errors_rad.end());
}

const char* TypeName(core::JunctionType t) {
  static constexpr const char* kNames[] = {"NONE", "END", "T", "L", "CROSS"};
  return kNames[static_cast<size_t>(t) < 5 ? static_cast<size_t>(t) : 0];
}

void Trace(std::ostream& out, int index, const core::LocalizeRequest& request, const MapPath& truth,
           const TrueCorridorGraph& graph, const core::LocalizeReply& reply) {
  out << "sequence " << index << ": " << (request.first_node_detected ? TypeName(request.first_junction) : "(inside)");
  for (const core::ObservedStep& s : request.steps) {
    out << " -" << static_cast<int>(std::lround(s.travelled_m)) << "m/" << s.objects.size() << "o-> "
        << TypeName(s.junction) << "@" << static_cast<int>(std::lround(s.turn_rad * 180 / std::numbers::pi));
  }
  out << " | truth";
  for (const uint64_t id : truth.junction_ids) out << " " << id << ":" << (id > 0 ? TypeName(graph.nodes[id - 1].type) : "?");
  out << " | " << (reply.status.ok() ? "" : reply.status.message());
  for (size_t i = 0; i < reply.hypotheses.size() && i < 3; ++i) {
    out << " [";
    for (const uint64_t id : reply.hypotheses[i].junction_ids) out << " " << id;
    out << " ] " << reply.hypotheses[i].weight;
  }
  out << "\n";
}

}  // namespace

LocalizationEvaluationOptions::LocalizationEvaluationOptions() : model(DefaultJunctionModelPath()) {
  map.run.map_id = map_id;
}

Status LocalizationEvaluationOptions::Validate() const {
  if (Status s = map.Validate(); !s.ok()) return s;
  if (Status s = graph.Validate(); !s.ok()) return s;
  if (Status s = walks.Validate(); !s.ok()) return s;
  if (Status s = observation.Validate(); !s.ok()) return s;
  if (sequences < 1) return InvalidArgument("sequences must be >= 1");
  if (hypotheses < 3) return InvalidArgument("hypotheses must be >= 3 (top-3 is scored)");
  return Status::Ok();
}

SequenceOutcome ScoreReply(const core::LocalizeReply& reply, const MapPath& truth) {
  SequenceOutcome out;
  out.counterpart = truth.counterpart;
  out.error = !reply.status.ok();
  bool wrong_seen = false;
  for (size_t i = 0; i < reply.hypotheses.size(); ++i) {
    const core::PathHypothesis& h = reply.hypotheses[i];
    if (out.rank < 0 && truth.counterpart == PathCounterpart::kFound && h.junction_ids == truth.junction_ids) {
      out.rank = static_cast<int>(i);
      out.true_weight = h.weight;
    } else if (!wrong_seen) {
      wrong_seen = true;
      out.best_wrong_weight = h.weight;
    }
  }
  return out;
}

LocalizationFigures Summarize(const std::vector<SequenceOutcome>& outcomes) {
  LocalizationFigures f;
  for (const SequenceOutcome& o : outcomes) {
    ++f.sequences;
    f.errors += o.error ? 1 : 0;
    if (o.counterpart == PathCounterpart::kUnmatchedNode) ++f.unmatched_node;
    if (o.counterpart == PathCounterpart::kNoMapEdge) ++f.no_map_edge;
    if (o.counterpart != PathCounterpart::kFound) continue;
    f.top1 += o.rank == 0 ? 1 : 0;
    f.top3 += o.rank >= 0 && o.rank < 3 ? 1 : 0;
    f.margins.push_back(o.true_weight - o.best_wrong_weight);
  }
  return f;
}

void Add(LocalizationFigures& total, const LocalizationFigures& part) {
  total.sequences += part.sequences;
  total.top1 += part.top1;
  total.top3 += part.top3;
  total.unmatched_node += part.unmatched_node;
  total.no_map_edge += part.no_map_edge;
  total.errors += part.errors;
  total.margins.insert(total.margins.end(), part.margins.begin(), part.margins.end());
}

double LocalizationFigures::top1_fraction() const { return Fraction(top1, sequences); }
double LocalizationFigures::top3_fraction() const { return Fraction(top3, sequences); }
double LocalizationFigures::top1_with_counterpart() const {
  return Fraction(top1, sequences - unmatched_node - no_map_edge);
}
double LocalizationFigures::median_margin() const {
  if (margins.empty()) return 0.0;
  std::vector<double> m = margins;
  std::nth_element(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(m.size() / 2), m.end());
  return m[m.size() / 2];
}

Result<LocalizationEvaluation> EvaluateLocalization(const sim::World& world, const LocalizationEvaluationOptions& options,
                                                    const LocalizerFactory& make) {
  if (Status s = options.Validate(); !s.ok()) return s;
  mapping::junctions::JunctionClassifierOptions classifier_options;
  classifier_options.model_path = options.model.string();
  auto classifier = mapping::junctions::CreateJunctionClassifier(classifier_options);
  if (!classifier.ok()) return classifier.status();

  const sim::SimulationOptions& simulation = options.map.run.simulation;
  const uint64_t seed = options.map.run.seed;
  auto graph = PlanCorridorGraph(world, options.map, options.graph);
  if (!graph.ok()) return graph.status();

  LocalizationEvaluation evaluation;
  evaluation.plan = world.name;
  auto fleet = MapFleetLayer(world, options.map);
  if (!fleet.ok()) return fleet.status();
  evaluation.map = std::move(fleet->map);
  const LocalizationLayer& layer = fleet->layer;
  evaluation.map_edges = layer.edges.size();
  evaluation.map_objects = layer.objects.size();
  evaluation.graph_nodes = graph->nodes.size();
  evaluation.graph_edges = graph->edges.size();

  const std::vector<sim::PlacedObject> objects = sim::MakeWorldSemantics(world, simulation.semantics, seed).objects;
  auto on_map = make(layer);
  if (!on_map.ok()) return on_map.status();
  auto map_of_node = MapJunctionsOfNodes(*graph, layer, options.map.scorer);
  if (!map_of_node.ok()) return map_of_node.status();
  std::optional<Localizer> on_truth;
  std::vector<uint64_t> truth_ids(graph->nodes.size());
  LocalizationLayer true_layer;
  if (options.oracle) {
    true_layer = TrueLocalizationLayer(*graph, world, objects);
    evaluation.true_objects_on_edges = true_layer.objects.size();
    auto made = make(true_layer);
    if (!made.ok()) return made.status();
    on_truth = std::move(made).value();
    for (size_t i = 0; i < truth_ids.size(); ++i) truth_ids[i] = i + 1;
  }

  SequenceSensors sensors;
  sensors.world = &world;
  sensors.objects = &objects;
  sensors.classifier = classifier->get();
  sensors.simulation = simulation;
  const sim::Rng root(seed);
  for (int i = 0; i < options.sequences; ++i) {
    // Stream 1000 + i: apart from whatever the fleet's run drew from the same seed.
    sim::Rng rng = root.Fork(1000 + static_cast<uint64_t>(i));
    auto walk = DrawCorridorWalk(*graph, options.walks, rng);
    if (!walk.ok()) return walk.status();
    auto observed = ObserveWalk(*walk, *graph, sensors, options.observation, rng);
    if (!observed.ok()) return observed.status();
    Pool(evaluation.sensed, observed->diagnostics);
    core::LocalizeRequest request = observed->request;
    request.map_id = options.map_id;
    request.robot_id = "sequence-" + std::to_string(i + 1);
    request.max_hypotheses = options.hypotheses;
    SequenceOutcome outcome = ScoreReply((*on_map)(request), MapPathOf(*walk, *map_of_node, layer));
    outcome.edges = walk->segments();
    outcome.starts_inside = walk->starts_inside;
    evaluation.outcomes.push_back(outcome);
    if (on_truth) {
      const MapPath truth = MapPathOf(*walk, truth_ids, true_layer);
      const core::LocalizeReply reply = (*on_truth)(request);
      if (options.trace != nullptr) Trace(*options.trace, i, request, truth, *graph, reply);
      SequenceOutcome on_true = ScoreReply(reply, truth);
      on_true.edges = outcome.edges;
      on_true.starts_inside = outcome.starts_inside;
      evaluation.oracle_outcomes.push_back(on_true);
    }
  }
  evaluation.on_map = Summarize(evaluation.outcomes);
  evaluation.on_truth = Summarize(evaluation.oracle_outcomes);
  return evaluation;
}

}  // namespace placegraph::eval
