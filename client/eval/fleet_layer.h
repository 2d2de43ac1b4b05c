// The two layers an evaluation localizes on: the plan's true corridor graph (the oracle's) and the
// junction layer a simulated fleet built through a real placegraphd. localize and routes read them.
#ifndef PLACEGRAPH_CLIENT_EVAL_FLEET_LAYER_H_
#define PLACEGRAPH_CLIENT_EVAL_FLEET_LAYER_H_

#include "client/eval/junction_map_evaluation.h"
#include "client/eval/localization_layer.h"
#include "client/eval/true_corridor_graph.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::eval {

// The simulator's small test building of `seed` (48 m x 36 m at 0.1 m, END, L, T and CROSS
// junctions): quick to map. The evaluations' --generated.
Result<sim::World> SmallGeneratedBuilding(uint64_t seed);

// The plan's true junctions (TrueJunctions with the fleet's semantics and seed) joined along its
// corridors. FAILED_PRECONDITION when it has no edge to drive; the builders' errors.
Result<TrueCorridorGraph> PlanCorridorGraph(const sim::World& world, const JunctionMapEvaluationOptions& fleet,
                                            const TrueCorridorGraphOptions& options);

struct FleetLayer {
  JunctionMapEvaluation map;  // the junction map scored against the plan's truth
  LocalizationLayer layer;    // as read once the junctions settled
};

// EvaluateJunctionMap's fleet and daemon; the layer is read with the junctions until they settle
// (the last read wins). Its errors, ReadDaemonLocalizationLayer's.
Result<FleetLayer> MapFleetLayer(const sim::World& world, const JunctionMapEvaluationOptions& fleet);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_FLEET_LAYER_H_
