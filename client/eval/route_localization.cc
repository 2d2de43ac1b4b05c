#include "client/eval/route_localization.h"

#include <cmath>
#include <optional>
#include <unordered_map>
#include <vector>

#include "client/eval/corridor_walk.h"
#include "client/eval/fleet_layer.h"
#include "client/eval/layer_routes.h"
#include "client/eval/map_path_truth.h"
#include "client/eval/path_localizer_factory.h"
#include "client/sim/room_semantics.h"
#include "service/mapping/junctions/junction_classifier_factory.h"

namespace placegraph::eval {
namespace {

double Fraction(double a, double b) { return b == 0 ? 0.0 : a / b; }

// One layer routes are planned and localized on, and how its junctions stand for the true nodes.
struct RouteLayer {
  const LocalizationLayer* layer = nullptr;
  std::optional<LayerRoutePlanner> planner;
  Localizer localize;
  std::vector<uint64_t> junction_of_node;                // per true node, its junction (0: none)
  std::unordered_map<uint64_t, size_t> node_of_junction;  // the inverse
  std::unordered_map<uint64_t, double> edge_length_m;     // per layer edge id
};

Result<RouteLayer> MakeRouteLayer(const LocalizationLayer& layer, std::vector<uint64_t> junction_of_node, double kappa) {
  RouteLayer out;
  out.layer = &layer;
  out.planner.emplace(layer, kappa);
  auto localize = PathLocalizerFactory()(layer);
  if (!localize.ok()) return localize.status();
  out.localize = std::move(localize).value();
  for (size_t i = 0; i < junction_of_node.size(); ++i) {
    if (junction_of_node[i] != 0) out.node_of_junction[junction_of_node[i]] = i;
  }
  out.junction_of_node = std::move(junction_of_node);
  for (const core::CorridorEdgeInfo& e : layer.edges) out.edge_length_m[e.edge_id] = e.length_m;
  return out;
}

size_t OtherEnd(const TrueCorridorEdge& e, size_t node) { return e.a == node ? e.b : e.a; }

// The route as true edges to drive: each layer edge's true edge between the true nodes of its
// ends (of several, the nearest in length); nullopt when a junction has no true node or two
// consecutive ones no true edge.
std::optional<std::vector<size_t>> TrueEdgesOf(const LayerRoute& route, const RouteLayer& layer,
                                               const TrueCorridorGraph& graph) {
  std::vector<size_t> edges;
  for (size_t i = 0; i + 1 < route.junction_ids.size(); ++i) {
    const auto from = layer.node_of_junction.find(route.junction_ids[i]);
    const auto to = layer.node_of_junction.find(route.junction_ids[i + 1]);
    if (from == layer.node_of_junction.end() || to == layer.node_of_junction.end()) return std::nullopt;
    const double length = layer.edge_length_m.at(route.edge_ids[i]);
    std::optional<size_t> best;
    for (const size_t e : graph.incident[from->second]) {
      if (OtherEnd(graph.edges[e], from->second) != to->second) continue;
      if (!best || std::abs(graph.edges[e].length_m - length) < std::abs(graph.edges[*best].length_m - length)) best = e;
    }
    if (!best) return std::nullopt;
    edges.push_back(*best);
  }
  return edges;
}

struct DriveContext {
  const TrueCorridorGraph* graph = nullptr;
  const SequenceSensors* sensors = nullptr;
  const RouteLocalizationOptions* options = nullptr;
};

// Drives `edges` from true node `start`; after edge k the last min(k, window) edges are observed
// (a window starts at the node the robot passed, Eq. 3) and localized on `layer`.
Status DriveAndLocalize(const DriveContext& c, size_t start, const std::vector<size_t>& edges, const RouteLayer& layer,
                        const sim::Rng& rng, CostFigures& into) {
  const LocalizationEvaluationOptions& loc = c.options->localization;
  std::vector<size_t> nodes{start};
  for (const size_t e : edges) nodes.push_back(OtherEnd(c.graph->edges[e], nodes.back()));
  const size_t window = static_cast<size_t>(c.options->window_edges);
  size_t localized = 0;
  for (size_t k = 1; k <= edges.size(); ++k) {
    const size_t first = k > window ? k - window : 0;
    const std::vector<size_t> driven(edges.begin() + static_cast<std::ptrdiff_t>(first),
                                     edges.begin() + static_cast<std::ptrdiff_t>(k));
    auto walk = MakeCorridorWalk(*c.graph, nodes[first], driven, false, 0.0, loc.walks.spacing_m);
    if (!walk.ok()) return walk.status();
    // Stream k: a prefix two routes share is observed alike, so their difference is the routes'.
    sim::Rng query_rng = rng.Fork(k);
    auto observed = ObserveWalk(*walk, *c.graph, *c.sensors, loc.observation, query_rng);
    if (!observed.ok()) return observed.status();
    core::LocalizeRequest request = std::move(observed->request);
    request.map_id = loc.map_id;
    request.robot_id = "route-robot";
    request.max_hypotheses = 3;
    const SequenceOutcome outcome =
        ScoreReply(layer.localize(request), MapPathOf(*walk, layer.junction_of_node, *layer.layer));
    ++into.queries;
    localized += outcome.counterpart == PathCounterpart::kFound && outcome.rank == 0 ? 1 : 0;
  }
  into.localized += localized;
  ++into.routes;
  into.route_fractions.push_back(Fraction(static_cast<double>(localized), static_cast<double>(edges.size())));
  for (const size_t e : edges) into.length_m += c.graph->edges[e].length_m;
  return Status::Ok();
}

// Routes true nodes a -> b by length and by localizability on `layer` and drives both.
Status RoutePair(const DriveContext& c, size_t a, size_t b, RouteLayer& layer, const sim::Rng& rng,
                 RouteFigures& figures) {
  ++figures.pairs;
  const uint64_t from = layer.junction_of_node[a], to = layer.junction_of_node[b];
  if (from == 0 || to == 0) {
    ++figures.no_counterpart;
    return Status::Ok();
  }
  const std::optional<LayerRoute> by_length = layer.planner->Find(from, to, core::RouteCost::kLength);
  const std::optional<LayerRoute> by_risk = layer.planner->Find(from, to, core::RouteCost::kLocalizable);
  if (!by_length || !by_risk) {
    ++figures.no_route;
    return Status::Ok();
  }
  const auto length_edges = TrueEdgesOf(*by_length, layer, *c.graph);
  const auto risk_edges = TrueEdgesOf(*by_risk, layer, *c.graph);
  if (!length_edges || !risk_edges) {
    ++figures.no_counterpart;
    return Status::Ok();
  }
  figures.differing += by_length->edge_ids != by_risk->edge_ids ? 1 : 0;
  if (Status s = DriveAndLocalize(c, a, *length_edges, layer, rng, figures.length); !s.ok()) return s;
  return DriveAndLocalize(c, a, *risk_edges, layer, rng, figures.localizable);
}

}  // namespace

RouteLocalizationOptions::RouteLocalizationOptions() { localization.map_id = localization.map.run.map_id = "routes"; }

Status RouteLocalizationOptions::Validate() const {
  if (Status s = localization.Validate(); !s.ok()) return s;
  if (pairs < 1) return InvalidArgument("pairs must be >= 1");
  if (window_edges < 1) return InvalidArgument("window_edges must be >= 1");
  if (!(kappa >= 0.0)) return InvalidArgument("kappa (κ) must be >= 0");
  return Status::Ok();
}

double CostFigures::localized_fraction() const {
  return Fraction(static_cast<double>(localized), static_cast<double>(queries));
}

double RouteFigures::length_overhead() const {
  return length.length_m == 0 ? 0.0 : localizable.length_m / length.length_m - 1.0;
}

PairedDifference RouteFigures::per_route_gain() const {
  return Pair(localizable.route_fractions, length.route_fractions);
}

void Add(RouteFigures& total, const RouteFigures& part) {
  total.pairs += part.pairs;
  total.no_route += part.no_route;
  total.no_counterpart += part.no_counterpart;
  total.differing += part.differing;
  for (auto [t, p] : {std::pair{&total.length, &part.length}, std::pair{&total.localizable, &part.localizable}}) {
    t->routes += p->routes;
    t->queries += p->queries;
    t->localized += p->localized;
    t->length_m += p->length_m;
    t->route_fractions.insert(t->route_fractions.end(), p->route_fractions.begin(), p->route_fractions.end());
  }
}

Result<RouteLocalizationEvaluation> EvaluateRouteLocalization(const sim::World& world,
                                                              const RouteLocalizationOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  const LocalizationEvaluationOptions& loc = options.localization;
  mapping::junctions::JunctionClassifierOptions classifier_options;
  classifier_options.model_path = loc.model.string();
  auto classifier = mapping::junctions::CreateJunctionClassifier(classifier_options);
  if (!classifier.ok()) return classifier.status();
  auto graph = PlanCorridorGraph(world, loc.map, loc.graph);
  if (!graph.ok()) return graph.status();

  const sim::SimulationOptions& simulation = loc.map.run.simulation;
  const uint64_t seed = loc.map.run.seed;
  const std::vector<sim::PlacedObject> objects = sim::MakeWorldSemantics(world, simulation.semantics, seed).objects;
  RouteLocalizationEvaluation evaluation;
  evaluation.plan = world.name;
  evaluation.graph_nodes = graph->nodes.size();
  evaluation.graph_edges = graph->edges.size();

  const LocalizationLayer true_layer = TrueLocalizationLayer(*graph, world, objects);
  std::vector<uint64_t> true_ids(graph->nodes.size());
  for (size_t i = 0; i < true_ids.size(); ++i) true_ids[i] = i + 1;
  auto oracle = MakeRouteLayer(true_layer, true_ids, options.kappa);
  if (!oracle.ok()) return oracle.status();

  std::optional<FleetLayer> fleet;
  std::optional<RouteLayer> on_map;
  if (options.fleet_map) {
    auto mapped = MapFleetLayer(world, loc.map);
    if (!mapped.ok()) return mapped.status();
    fleet = std::move(mapped).value();
    evaluation.map_junctions = fleet->layer.junctions.size();
    evaluation.map_edges = fleet->layer.edges.size();
    evaluation.map_precision = fleet->map.score.precision;
    evaluation.map_recall = fleet->map.score.recall;
    auto matched = MapJunctionsOfNodes(*graph, fleet->layer, loc.map.scorer);
    if (!matched.ok()) return matched.status();
    auto made = MakeRouteLayer(fleet->layer, std::move(matched).value(), options.kappa);
    if (!made.ok()) return made.status();
    on_map = std::move(made).value();
  }

  SequenceSensors sensors;
  sensors.world = &world;
  sensors.objects = &objects;
  sensors.classifier = classifier->get();
  sensors.simulation = simulation;
  const DriveContext context{&*graph, &sensors, &options};
  std::vector<size_t> ends;
  for (size_t i = 0; i < graph->nodes.size(); ++i) {
    if (!graph->incident[i].empty()) ends.push_back(i);
  }
  // Streams from 3000: apart from the fleet's run and the localize evaluation's sequences.
  const sim::Rng root(seed);
  sim::Rng pick = root.Fork(3000);
  const auto draw = [&] { return ends[static_cast<size_t>(pick.UniformInt(0, static_cast<int64_t>(ends.size()) - 1))]; };
  for (int i = 0; i < options.pairs; ++i) {
    const size_t a = draw();
    size_t b = draw();
    while (b == a) b = draw();  // an edge has two ends, so there are two
    const sim::Rng drive = root.Fork(4000 + static_cast<uint64_t>(i));
    if (Status s = RoutePair(context, a, b, *oracle, drive, evaluation.oracle); !s.ok()) return s;
    if (on_map) {
      if (Status s = RoutePair(context, a, b, *on_map, drive, evaluation.fleet_map); !s.ok()) return s;
    }
  }
  return evaluation;
}

}  // namespace placegraph::eval
