#include "client/eval/fleet_layer.h"

#include <optional>
#include <utility>

#include "client/eval/true_junctions.h"

namespace placegraph::eval {

Result<sim::World> SmallGeneratedBuilding(uint64_t seed) {
  sim::BuildingOptions building;
  building.width_m = 48.0;
  building.height_m = 36.0;
  building.resolution_m = 0.1;
  building.seed = seed;
  sim::LandmarkOptions landmarks;
  landmarks.seed = seed;
  return sim::MakeGeneratedWorld(building, landmarks);
}

Result<TrueCorridorGraph> PlanCorridorGraph(const sim::World& world, const JunctionMapEvaluationOptions& fleet,
                                            const TrueCorridorGraphOptions& options) {
  const sim::SimulationOptions& simulation = fleet.run.simulation;
  const uint64_t seed = fleet.run.seed;
  auto truth = TrueJunctions(world, simulation.semantics, seed, fleet.truth);
  if (!truth.ok()) return truth.status();
  auto graph = BuildTrueCorridorGraph(world, *truth, CorridorLabels(world, simulation.semantics, seed), options);
  if (!graph.ok()) return graph.status();
  if (graph->edges.empty()) {
    return FailedPrecondition("plan '" + world.name + "' has no corridor edge between true junctions to drive");
  }
  return graph;
}

Result<FleetLayer> MapFleetLayer(const sim::World& world, const JunctionMapEvaluationOptions& fleet) {
  std::optional<LocalizationLayer> layer;
  auto mapped = EvaluateJunctionMap(world, fleet, [&](Client& client, const std::string& map_id)
                                                      -> Result<std::vector<JunctionPoint>> {
    auto read = ReadDaemonLocalizationLayer(client, map_id);
    if (!read.ok()) return read.status();
    std::vector<JunctionPoint> points;
    for (const core::JunctionInfo& j : read->junctions) points.push_back({j.type, Eigen::Vector2d(j.x, j.y)});
    layer = std::move(read).value();
    return points;
  });
  if (!mapped.ok()) return mapped.status();
  if (!layer) return Internal("the junction layer of map '" + fleet.run.map_id + "' was never read");
  return FleetLayer{std::move(mapped).value(), std::move(*layer)};
}

}  // namespace placegraph::eval
