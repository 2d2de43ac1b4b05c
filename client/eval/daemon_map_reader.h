// Reads one map's place layer from a running placegraphd over DDS (map_query LIST_KEYFRAMES and
// LIST_PLACES), so any live map can be scored. The daemon path and `placegraph-eval score` call it.
#ifndef PLACEGRAPH_CLIENT_EVAL_DAEMON_MAP_READER_H_
#define PLACEGRAPH_CLIENT_EVAL_DAEMON_MAP_READER_H_

#include <string>
#include <vector>

#include "client/client.h"
#include "client/eval/mapped_run.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::eval {

struct DaemonMap {
  MappedRun map;                              // keyframe places with merges followed, live edges
  std::vector<core::KeyframeInfo> keyframes;  // every stored keyframe, by stamp (ties: robot, id)
  std::vector<core::PlaceInfo> places;        // as listed, merged ones included
};

// Asks `client`'s service for every robot's keyframes in `map_id` and for its places. Errors: the
// query's (kTimeout, kNotFound for an unknown map). Robots with more keyframes than one list
// reply carries are read page by page (QueryMapLayer).
Result<DaemonMap> ReadDaemonMap(Client& client, const std::string& map_id);

// The keyframes of `map` as the scorer orders them (by stamp).
std::vector<core::KeyframeRef> KeyframeOrder(const DaemonMap& map);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_DAEMON_MAP_READER_H_
