// A map's junction layer as the localizer reads it (junctions, corridor edges, edge objects): read
// from a placegraphd, or made from a building's truth for the oracle comparison. Localization eval.
#ifndef PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_LAYER_H_
#define PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_LAYER_H_

#include <string>
#include <vector>

#include "client/client.h"
#include "client/eval/true_corridor_graph.h"
#include "client/sim/room_semantics.h"
#include "client/sim/world.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct LocalizationLayer {
  std::vector<core::JunctionInfo> junctions;
  std::vector<core::CorridorEdgeInfo> edges;
  std::vector<core::EdgeObject> objects;
};

// The layer of `map_id` from a running daemon: junctions and edges from the junctions query, edge
// objects from a map snapshot (the one query that carries them). Errors: the queries', the
// snapshot's decoding, kFailedPrecondition when a reply lists fewer junctions or edges than the map has.
Result<LocalizationLayer> ReadDaemonLocalizationLayer(Client& client, const std::string& map_id);

// The oracle map: the true graph as a layer, junction i + 1 for node i with its true type, edge
// e + 1 for edge e with its path's length and bend (arriving at `to` against leaving `from`, as
// the junction layer measures it), and every object within lateral_m of an edge's line, in line
// of sight of its path and projecting onto it (within 1 m past either end) as an edge object
// of that edge, seen both ways.
LocalizationLayer TrueLocalizationLayer(const TrueCorridorGraph& graph, const sim::World& world,
                                        const std::vector<sim::PlacedObject>& objects, double lateral_m = 3.0);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_LOCALIZATION_LAYER_H_
