// What `placegraph junctions` prints: the junctions reply and, with --objects, the edge objects
// of the map's snapshot. The junctions command fills it; its test builds one by hand.
#ifndef PLACEGRAPH_CLIENT_CLI_JUNCTION_LAYER_LISTING_H_
#define PLACEGRAPH_CLIENT_CLI_JUNCTION_LAYER_LISTING_H_

#include <vector>

#include "service/core/queries.h"
#include "service/core/status.h"
#include "service/snapshot/map_snapshot.h"

namespace placegraph::cli {

struct JunctionLayerListing {
  Status status;
  core::JunctionsReply layer;
  bool with_objects = false;                  // --objects was given
  std::vector<snapshot::EdgeObject> objects;  // by (edge, object id)
};

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_JUNCTION_LAYER_LISTING_H_
