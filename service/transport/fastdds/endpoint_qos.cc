#include "service/transport/fastdds/endpoint_qos.h"

#include <algorithm>
#include <cstdint>

namespace placegraph::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;

// Cache changes Fast DDS allocates up front; more are allocated as the history grows.
constexpr int32_t kInitiallyAllocatedSamples = 64;

// What writers and readers share. Resource limits: Fast DDS defaults to max_samples 5000,
// max_instances 10 and max_samples_per_instance 400, too few for a KEEP_ALL ingest history (the
// writer would block, then fail, beyond them) and inconsistent with depth 10000. In Fast DDS
// 2.9.1 a limit <= 0 (LENGTH_UNLIMITED is -1) means unlimited; placegraph never asks for that and
// sets every limit to the class's sample count, so memory stays bounded and a full KEEP_ALL
// writer blocks for max_blocking_time and then reports the write as refused.
template <typename Qos>
void Apply(const EndpointQos& endpoint, Qos& qos) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = endpoint.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                   : dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = endpoint.keep_all ? dds::KEEP_ALL_HISTORY_QOS : dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = endpoint.samples;
  qos.resource_limits().max_samples = endpoint.samples;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = endpoint.samples;
  qos.resource_limits().allocated_samples = std::min(endpoint.samples, kInitiallyAllocatedSamples);
  // Keyframes may reach ~4 MB and a MapQueryReply's maximum is far larger: allocate each
  // payload at the size it has instead of preallocating the type's maximum per sample.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  // Shared-memory data sharing is not loopback UDP; keep all traffic on the configured transport.
  qos.data_sharing().off();
}

}  // namespace

dds::DataWriterQos WriterQos(const EndpointQos& endpoint) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  Apply(endpoint, qos);
  // Fast DDS's default is 3 s (see EndpointQos::heartbeat_period).
  const auto period_ns = std::chrono::nanoseconds(endpoint.heartbeat_period).count();
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(
      static_cast<int32_t>(period_ns / 1000000000), static_cast<uint32_t>(period_ns % 1000000000));
  return qos;
}

dds::DataReaderQos ReaderQos(const EndpointQos& endpoint) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  Apply(endpoint, qos);
  return qos;
}

}  // namespace placegraph::transport::fastdds
