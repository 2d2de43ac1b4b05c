// Turn-by-turn directions a person can read for a found path: the turn at each junction by its
// type, places by their category, and the distance to the next instruction. The route handler
// makes the reply's steps with it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_DIRECTIONS_H_
#define PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_DIRECTIONS_H_

#include <string>
#include <vector>

#include "service/core/queries.h"
#include "service/mapping/routing/route_graph.h"
#include "service/mapping/routing/route_options.h"
#include "service/mapping/routing/route_search.h"

namespace placegraph::mapping::routing {

// "turn left", "turn right", "go straight", "turn around": the heading change from segment
// (a -> b) to (b -> c), left positive.
std::string TurnAt(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const RouteOptions& options);

// "the kitchen (place 3)", "place 4", "T junction 12".
std::string DescribeNode(const RouteGraph& graph, uint32_t index);

// One step per node of `path`: the first "start at ...", each junction passed "at T junction 12
// turn left" (with the metres walked since the last instruction when it is not the first),
// places passed "through the corridor (place 7)", the last "8.4 m to the kitchen (place 3)".
// An instruction is cut to `max_instruction` bytes.
std::vector<core::RouteStep> Directions(const RouteGraph& graph, const SearchPath& path,
                                        const RouteOptions& options, size_t max_instruction);

}  // namespace placegraph::mapping::routing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ROUTING_ROUTE_DIRECTIONS_H_
