// Fast DDS QoS objects of the vendor-neutral EndpointQos (endpoint_qos.h one folder up), with what
// Fast DDS needs besides. Used by this adapter's Participant.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_ENDPOINT_QOS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_ENDPOINT_QOS_H_

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "service/transport/endpoint_qos.h"

namespace placegraph::transport::fastdds {

eprosima::fastdds::dds::DataWriterQos WriterQos(const EndpointQos& endpoint);
eprosima::fastdds::dds::DataReaderQos ReaderQos(const EndpointQos& endpoint);

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_ENDPOINT_QOS_H_
