// Cyclone DDS QoS objects of the vendor-neutral EndpointQos (endpoint_qos.h one folder up), plus
// what Cyclone needs to behave on the wire as the Fast DDS adapter does. Used by this adapter's
// Participant.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_ENDPOINT_QOS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_ENDPOINT_QOS_H_

#include <memory>

#include <dds/dds.h>

#include "service/transport/endpoint_qos.h"

namespace placegraph::transport::cyclonedds {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr WriterQos(const EndpointQos& endpoint);
QosPtr ReaderQos(const EndpointQos& endpoint);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_ENDPOINT_QOS_H_
