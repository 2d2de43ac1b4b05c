// The QoS of every placegraph writer and reader as vendor-neutral data (DESIGN.md, "Interfaces"):
// DdsTransport picks it per topic, each vendor adapter maps it to its own QoS objects (and adds
// what its vendor needs to behave the same on the wire).
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_ENDPOINT_QOS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_ENDPOINT_QOS_H_

#include <chrono>
#include <cstdint>
#include <string>

#include "service/transport/transport_interface.h"

namespace placegraph::transport {

enum class QosClass {
  kIngest,        // keyframes, detections, scans, loop_closures: RELIABLE KEEP_ALL TRANSIENT_LOCAL
  kFeedback,      // acks, rejects: RELIABLE VOLATILE KEEP_LAST 1000
  kMapEvents,     // map_events: RELIABLE TRANSIENT_LOCAL KEEP_LAST 10000
  kRequestReply,  // every */request and */reply topic: RELIABLE VOLATILE KEEP_LAST 100
};

QosClass QosClassOf(Topic topic);

// Every endpoint is RELIABLE, set explicitly on both sides (Fast DDS readers default to best
// effort). The types have no key, so each topic is one instance.
struct EndpointQos {
  QosClass qos_class = QosClass::kRequestReply;
  bool transient_local = false;  // else VOLATILE
  bool keep_all = false;         // else KEEP_LAST `samples`
  // KEEP_LAST depth, or the KEEP_ALL bound; every resource limit (samples, samples per instance)
  // is this count too, so memory stays bounded and a full KEEP_ALL writer blocks, then refuses.
  int32_t samples = 1;
  // How often a reliable writer announces what it holds. Vendors default to seconds; a lost
  // fragment of a large sample is only re-sent after the reader answers a heartbeat, so a short
  // period keeps a 1 MB reply from stalling for seconds; on loopback the extra heartbeats cost
  // nothing. (Fast DDS sets it per writer; Cyclone reads it from its configuration.)
  std::chrono::milliseconds heartbeat_period{100};
  // DDS partition of the endpoint's publisher or subscriber: "" the default one. With DDS
  // Security a robot's ingest writers use its certificate's CN and the daemon's readers "*".
  std::string partition;
};

// `ingest_history_limit` (TransportOptions) bounds the KEEP_ALL history of kIngest endpoints and is
// ignored by the other classes.
EndpointQos QosOf(QosClass qos_class, int ingest_history_limit);

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_ENDPOINT_QOS_H_
