#include "service/transport/fastdds/endpoint_qos.h"

#include <algorithm>
#include <cstdint>

namespace placegraph::transport::fastdds {
namespace {

namespace dds = eprosima::fastdds::dds;

constexpr int32_t kFeedbackDepth = 1000;
constexpr int32_t kMapEventsDepth = 10000;
constexpr int32_t kRequestReplyDepth = 100;
// Cache changes Fast DDS allocates up front; more are allocated as the history grows.
constexpr int32_t kInitiallyAllocatedSamples = 64;
// Fast DDS's default is 3 s. A lost fragment of a large sample is only re-sent after the reader
// answers a heartbeat, so a short period keeps a 1 MB reply from stalling for seconds; on
// loopback the extra heartbeats cost nothing.
constexpr int32_t kHeartbeatPeriodMs = 100;

struct Shape {
  dds::ReliabilityQosPolicyKind reliability = dds::RELIABLE_RELIABILITY_QOS;
  dds::DurabilityQosPolicyKind durability = dds::VOLATILE_DURABILITY_QOS;
  dds::HistoryQosPolicyKind history = dds::KEEP_LAST_HISTORY_QOS;
  int32_t samples = 1;  // KEEP_LAST depth, or the KEEP_ALL bound
};

Shape ShapeOf(QosClass qos_class, int ingest_history_limit) {
  switch (qos_class) {
    case QosClass::kIngest:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS,
              dds::KEEP_ALL_HISTORY_QOS, ingest_history_limit};
    case QosClass::kFeedback:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS,
              dds::KEEP_LAST_HISTORY_QOS, kFeedbackDepth};
    case QosClass::kMapEvents:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS,
              dds::KEEP_LAST_HISTORY_QOS, kMapEventsDepth};
    case QosClass::kRequestReply:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS,
              dds::KEEP_LAST_HISTORY_QOS, kRequestReplyDepth};
  }
  return {};
}

// What writers and readers share. Resource limits: Fast DDS defaults to max_samples 5000,
// max_instances 10 and max_samples_per_instance 400, too few for a KEEP_ALL ingest history (the
// writer would block, then fail, beyond them) and inconsistent with depth 10000. In Fast DDS
// 2.9.1 a limit <= 0 (LENGTH_UNLIMITED is -1) means unlimited; placegraph never asks for that and
// sets every limit to the class's sample count, so memory stays bounded and a full KEEP_ALL
// writer blocks for max_blocking_time and then reports the write as refused. The types have no
// key, so each topic is one instance.
template <typename Qos>
void ApplyShape(const Shape& shape, Qos& qos) {
  qos.reliability().kind = shape.reliability;
  qos.durability().kind = shape.durability;
  qos.history().kind = shape.history;
  qos.history().depth = shape.samples;
  qos.resource_limits().max_samples = shape.samples;
  qos.resource_limits().max_instances = 1;
  qos.resource_limits().max_samples_per_instance = shape.samples;
  qos.resource_limits().allocated_samples = std::min(shape.samples, kInitiallyAllocatedSamples);
  // Keyframes may reach ~4 MB and a MapQueryReply's maximum is far larger: allocate each
  // payload at the size it has instead of preallocating the type's maximum per sample.
  qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  // Shared-memory data sharing is not loopback UDP; keep all traffic on the configured transport.
  qos.data_sharing().off();
}

}  // namespace

QosClass QosClassOf(Topic topic) {
  switch (topic) {
    case Topic::kKeyframes:
    case Topic::kDetections:
    case Topic::kScans:
    case Topic::kLoopClosures:
      return QosClass::kIngest;
    case Topic::kAcks:
    case Topic::kRejects:
      return QosClass::kFeedback;
    case Topic::kMapEvents:
      return QosClass::kMapEvents;
  }
  return QosClass::kFeedback;
}

dds::DataWriterQos WriterQos(QosClass qos_class, int ingest_history_limit) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  ApplyShape(ShapeOf(qos_class, ingest_history_limit), qos);
  qos.reliable_writer_qos().times.heartbeatPeriod =
      eprosima::fastrtps::Duration_t(0, kHeartbeatPeriodMs * 1000000u);
  return qos;
}

dds::DataReaderQos ReaderQos(QosClass qos_class, int ingest_history_limit) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  ApplyShape(ShapeOf(qos_class, ingest_history_limit), qos);
  return qos;
}

}  // namespace placegraph::transport::fastdds
