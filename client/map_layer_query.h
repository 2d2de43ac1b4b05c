// Reads one map's keyframes (every robot's) and places from placegraphd with several map queries,
// so a tool can show or score the whole place layer. `placegraph render` and placegraph-eval call it.
#ifndef PLACEGRAPH_CLIENT_MAP_LAYER_QUERY_H_
#define PLACEGRAPH_CLIENT_MAP_LAYER_QUERY_H_

#include <string>

#include "client/client.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph {

// One reply holding `map_id`'s places (LIST_PLACES, merged ones included) and every keyframe of
// every robot the daemon's status lists for the map (LIST_KEYFRAMES pages of up to 4096, paged
// back by id), robot by robot in id order. Blocks up to the client's timeout per query. Errors:
// the first failing query's (kNotFound for an unknown map, kTimeout).
Result<core::MapQueryReply> QueryMapLayer(Client& client, const std::string& map_id);

// One reply holding every place of `map_id` (LIST_PLACES paged by id, merged ones included).
// Errors: the first failing query's.
Result<core::MapQueryReply> QueryAllPlaces(Client& client, const std::string& map_id);

}  // namespace placegraph

#endif  // PLACEGRAPH_CLIENT_MAP_LAYER_QUERY_H_
