// A map snapshot moved between placegraphd and a file, a chunk at a time over the snapshot and
// import services: `placegraph export` and `placegraph import` call it. The bytes are opaque here
// (service/snapshot/ reads them).
#ifndef PLACEGRAPH_CLIENT_SNAPSHOT_TRANSFER_H_
#define PLACEGRAPH_CLIENT_SNAPSHOT_TRANSFER_H_

#include <string>
#include <string_view>

#include "client/client.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph {

// The snapshot the daemon takes of `map_id`, all its chunks. Errors: the first failing
// request's (kNotFound for an unknown map; kInternal when the chunks disagree on the snapshot).
Result<std::string> FetchMapSnapshot(Client& client, const std::string& map_id);

// Sends `bytes` to be restored as the new map `map_id`; the last chunk's reply. Errors: the
// first failing chunk's (kAlreadyExists when the map exists, kInvalidArgument for a bad file).
Result<core::ImportReply> SendMapSnapshot(Client& client, const std::string& map_id, std::string_view bytes);

}  // namespace placegraph

#endif  // PLACEGRAPH_CLIENT_SNAPSHOT_TRANSFER_H_
