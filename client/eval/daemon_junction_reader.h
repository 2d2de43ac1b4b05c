// Reads a map's junctions from a running placegraphd (the junctions query) as scorer points, so
// the junction map a daemon keeps can be scored. The junction-map evaluation calls it.
#ifndef PLACEGRAPH_CLIENT_EVAL_DAEMON_JUNCTION_READER_H_
#define PLACEGRAPH_CLIENT_EVAL_DAEMON_JUNCTION_READER_H_

#include <string>
#include <vector>

#include "client/client.h"
#include "client/eval/junction_map_scorer.h"
#include "service/core/status.h"

namespace placegraph::eval {

// Every junction of `map_id`, by id. Errors: the query's (kTimeout, kNotFound for an unknown map),
// kFailedPrecondition when the reply lists fewer junctions than the map has (the wire bound).
Result<std::vector<JunctionPoint>> ReadDaemonJunctions(Client& client, const std::string& map_id);

}  // namespace placegraph::eval

#endif  // PLACEGRAPH_CLIENT_EVAL_DAEMON_JUNCTION_READER_H_
