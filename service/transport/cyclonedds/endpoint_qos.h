// The QoS of every placegraph Cyclone DDS writer and reader: the same shape per topic class as the
// Fast DDS adapter (fastdds/endpoint_qos.cc), plus what Cyclone needs to behave the same on the
// wire. Used by CycloneDdsTransport.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_ENDPOINT_QOS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_ENDPOINT_QOS_H_

#include <memory>

#include <dds/dds.h>

#include "service/transport/transport_interface.h"

namespace placegraph::transport::cyclonedds {

enum class QosClass {
  kIngest,        // keyframes, detections, scans, loop_closures: RELIABLE KEEP_ALL TRANSIENT_LOCAL
  kFeedback,      // acks, rejects: RELIABLE VOLATILE KEEP_LAST 1000
  kMapEvents,     // map_events: RELIABLE TRANSIENT_LOCAL KEEP_LAST 10000
  kRequestReply,  // every */request and */reply topic: RELIABLE VOLATILE KEEP_LAST 100
};

QosClass QosClassOf(Topic topic);

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

// `ingest_history_limit` (TransportOptions) bounds the KEEP_ALL history of kIngest endpoints and is
// ignored by the other classes.
QosPtr WriterQos(QosClass qos_class, int ingest_history_limit);
QosPtr ReaderQos(QosClass qos_class, int ingest_history_limit);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_ENDPOINT_QOS_H_
