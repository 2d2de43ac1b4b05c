// What the edge-object layer needs of the junction layer: the corridor edges as segments, and
// after each scan the traversals and removed edges. The junction mapper and placegraph-eval call it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_JUNCTION_LAYER_FEED_H_
#define PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_JUNCTION_LAYER_FEED_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "service/core/junction_graph.h"
#include "service/mapping/edge_objects/edge_object_layer.h"
#include "service/mapping/edge_objects/edge_object_placement.h"
#include "service/mapping/junction_layer/junction_layer.h"

namespace placegraph::mapping::edge_objects {

// The stored corridor edge `stored_edge_id` (kCorridorEdgeIdBase + the layer's id) between its
// junctions as they are now; none when it or one of its junctions is gone.
std::optional<EdgeGeometry> CorridorEdgeGeometry(const junction_layer::JunctionLayer& layer, uint64_t stored_edge_id);

// Hands `objects` what one scan did to `layer` (`changes`, the scan's): removed edges, then the
// traversals the layer reports (taken from it).
void FeedLayerChanges(junction_layer::JunctionLayer& layer, const std::vector<core::JunctionChange>& changes,
                      EdgeObjectLayer& objects);

}  // namespace placegraph::mapping::edge_objects

#endif  // PLACEGRAPH_SERVICE_MAPPING_EDGE_OBJECTS_JUNCTION_LAYER_FEED_H_
