// Waiting until DDS has delivered a robot's unacknowledged topics: the service acknowledges
// keyframes only, and scans still in a writer's history are lost when the participant closes.
// placegraph-replay-carmen and the junction-map evaluation call it before they stop publishing.
#ifndef PLACEGRAPH_CLIENT_DELIVERY_WAIT_H_
#define PLACEGRAPH_CLIENT_DELIVERY_WAIT_H_

#include <chrono>

#include "client/client.h"
#include "service/core/status.h"
#include "service/transport/transport_interface.h"

namespace placegraph {

// Blocks until every sample `client` wrote on `topic` (detections, scans or loop closures) is
// acknowledged by each matched reader at the DDS level, then drops them from the writer history.
// Call once the writes are done. Errors: kTimeout at `deadline` (also when nothing was ever
// written on the topic or no reader is matched), the transport's.
Status WaitUntilDelivered(Client& client, transport::Topic topic, std::chrono::steady_clock::time_point deadline);

}  // namespace placegraph

#endif  // PLACEGRAPH_CLIENT_DELIVERY_WAIT_H_
