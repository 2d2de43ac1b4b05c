#include "service/transport/cyclonedds/endpoint_qos.h"

namespace placegraph::transport::cyclonedds {
namespace {

// Cyclone throttles a reliable writer on unacknowledged bytes (Internal/Watermarks/WhcHigh,
// 500 kB by default), not on its history bound: one 4 MB keyframe or a burst of small ones
// exceeds it at once, and each later write waits for acknowledgements. Cyclone's default of
// 100 ms would refuse writes a robot should simply wait through; 30 s outlasts the lease (20 s for
// Fast DDS peers) after which a vanished daemon no longer holds writes back.
constexpr dds_duration_t kIngestMaxBlocking = DDS_SECS(30);
constexpr dds_duration_t kDefaultMaxBlocking = DDS_MSECS(100);

// What writers and readers share. The heartbeat period is not a Cyclone QoS (it comes from the
// configuration), so EndpointQos::heartbeat_period is not applied here.
QosPtr CommonQos(const EndpointQos& endpoint) {
  QosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE,
                       endpoint.qos_class == QosClass::kIngest ? kIngestMaxBlocking
                                                               : kDefaultMaxBlocking);
  dds_qset_durability(qos.get(), endpoint.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL
                                                          : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos.get(), endpoint.keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                   endpoint.samples);
  dds_qset_resource_limits(qos.get(), endpoint.samples, 1, endpoint.samples);
  return qos;
}

}  // namespace

QosPtr WriterQos(const EndpointQos& endpoint) {
  QosPtr qos = CommonQos(endpoint);
  // A TRANSIENT_LOCAL writer serves late joiners from its durability_service history, not from
  // its history QoS, and that defaults to KEEP_LAST 1: a late joiner would get one sample. Give
  // it the history's own shape (KEEP_ALL for ingest: until ReleaseHistory replaces the writer).
  if (endpoint.transient_local) {
    dds_qset_durability_service(qos.get(), 0,
                                endpoint.keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
                                endpoint.samples, endpoint.samples, 1, endpoint.samples);
  }
  // Fast DDS 2.9 reads XCDR1 only; Cyclone picks it for @final types anyway, say so explicitly.
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  return qos;
}

QosPtr ReaderQos(const EndpointQos& endpoint) { return CommonQos(endpoint); }

}  // namespace placegraph::transport::cyclonedds
