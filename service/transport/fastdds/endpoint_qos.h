// The QoS of every placegraph DataWriter and DataReader (DESIGN.md, "Interfaces"), set explicitly
// on both sides because Fast DDS readers default to best effort. Used by FastDdsTransport.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_ENDPOINT_QOS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_ENDPOINT_QOS_H_

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "service/transport/transport_interface.h"

namespace placegraph::transport::fastdds {

enum class QosClass {
  kIngest,        // keyframes, detections, scans, loop_closures: RELIABLE KEEP_ALL TRANSIENT_LOCAL
  kFeedback,      // acks, rejects: RELIABLE VOLATILE KEEP_LAST 1000
  kMapEvents,     // map_events: RELIABLE TRANSIENT_LOCAL KEEP_LAST 10000
  kRequestReply,  // every */request and */reply topic: RELIABLE VOLATILE KEEP_LAST 100
};

QosClass QosClassOf(Topic topic);

// `ingest_history_limit` (TransportOptions) bounds the KEEP_ALL history of kIngest endpoints and is
// ignored by the other classes.
eprosima::fastdds::dds::DataWriterQos WriterQos(QosClass qos_class, int ingest_history_limit);
eprosima::fastdds::dds::DataReaderQos ReaderQos(QosClass qos_class, int ingest_history_limit);

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_ENDPOINT_QOS_H_
