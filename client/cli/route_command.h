// `placegraph route`: how its --from, --to and --avoid values are read (README "Routes"), for the
// command and its tests.
#ifndef PLACEGRAPH_CLIENT_CLI_ROUTE_COMMAND_H_
#define PLACEGRAPH_CLIENT_CLI_ROUTE_COMMAND_H_

#include <string>

#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::cli {

// Sets the start (`from`) or the goal of `request` from one end as typed: "place:12", "junction:5",
// "12" (a place), "x,y" (a pose, metres), and for the goal only "category:kitchen",
// "class:refrigerator" (a COCO name, or its id). kInvalidArgument naming the value otherwise.
Status ParseRouteEnd(const std::string& text, bool from, core::RouteRequest& request);

// Adds a comma-separated --avoid list to `request`: nodes as above (no poses) and "edge:ID".
Status ParseRouteAvoid(const std::string& text, core::RouteRequest& request);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_ROUTE_COMMAND_H_
