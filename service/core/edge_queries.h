// The `edge` service (`placegraph edge block|open|list|restrict|unrestrict`): mark a map's edge
// blocked or open, restrict it for one robot, list what is said of the map's edges. The daemon's
// edge handler answers it; both DDS adapters carry it (v1/edge/request|reply).
#ifndef PLACEGRAPH_SERVICE_CORE_EDGE_QUERIES_H_
#define PLACEGRAPH_SERVICE_CORE_EDGE_QUERIES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::core {

enum class EdgeCommand : uint8_t { kList = 0, kBlock, kOpen, kRestrict, kUnrestrict };

struct EdgeRequest {
  std::string map_id;
  EdgeCommand command = EdgeCommand::kList;
  uint64_t edge_id = 0;   // every command but kList; as stored (place edge, corridor edge, membership)
  std::string robot_id;   // kRestrict / kUnrestrict: the robot; kBlock / kOpen: who (empty: "cli")
  std::string reason;     // kBlock / kRestrict: why, shown to people
};

// One edge that has something said of it: a state, a restriction or traversal times.
struct EdgeListing {
  uint64_t edge_id = 0;
  NodeKind from_kind = NodeKind::kPlace;
  uint64_t from_id = 0;
  NodeKind to_kind = NodeKind::kPlace;
  uint64_t to_id = 0;
  double length_m = 0;
  uint32_t traversals = 0;   // the layer's count
  bool blocked = false;
  std::string reason;        // of the last block or open
  std::string changed_by;
  int64_t changed_ns = 0;    // 0: never marked
  uint64_t timed_traversals = 0;  // traversal times learned
  double mean_s = 0, p50_s = 0, p90_s = 0;
  bool operator==(const EdgeListing&) const = default;
};

struct EdgeRestrictionInfo {
  uint64_t edge_id = 0;
  std::string robot_id;
  std::string reason;
  bool operator==(const EdgeRestrictionInfo&) const = default;
};

struct EdgeReply {
  Status status;  // kNotFound: unknown map or edge (the message says which); kInvalidArgument: bad request
  std::vector<EdgeListing> edges;               // kList: by edge id; a change: the edge as it now is
  std::vector<EdgeRestrictionInfo> restrictions;  // kList: by robot, edge
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_EDGE_QUERIES_H_
