#include "service/transport/cyclonedds/endpoint_qos.h"

#include <cstdint>

namespace placegraph::transport::cyclonedds {
namespace {

constexpr int32_t kFeedbackDepth = 1000;
constexpr int32_t kMapEventsDepth = 10000;
constexpr int32_t kRequestReplyDepth = 100;
// Cyclone throttles a reliable writer on unacknowledged bytes (Internal/Watermarks/WhcHigh,
// 500 kB by default), not on its history bound: one 4 MB keyframe or a burst of small ones
// exceeds it at once, and each later write waits for acknowledgements. Cyclone's default of
// 100 ms would refuse writes a robot should simply wait through; 30 s outlasts the lease (20 s for
// Fast DDS peers) after which a vanished daemon no longer holds writes back.
constexpr dds_duration_t kIngestMaxBlocking = DDS_SECS(30);
constexpr dds_duration_t kDefaultMaxBlocking = DDS_MSECS(100);

struct Shape {
  dds_durability_kind_t durability = DDS_DURABILITY_VOLATILE;
  dds_history_kind_t history = DDS_HISTORY_KEEP_LAST;
  int32_t samples = 1;  // KEEP_LAST depth, or the KEEP_ALL bound
  dds_duration_t max_blocking = kDefaultMaxBlocking;
};

Shape ShapeOf(QosClass qos_class, int ingest_history_limit) {
  switch (qos_class) {
    case QosClass::kIngest:
      return {DDS_DURABILITY_TRANSIENT_LOCAL, DDS_HISTORY_KEEP_ALL, ingest_history_limit,
              kIngestMaxBlocking};
    case QosClass::kFeedback:
      return {DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, kFeedbackDepth};
    case QosClass::kMapEvents:
      return {DDS_DURABILITY_TRANSIENT_LOCAL, DDS_HISTORY_KEEP_LAST, kMapEventsDepth};
    case QosClass::kRequestReply:
      return {DDS_DURABILITY_VOLATILE, DDS_HISTORY_KEEP_LAST, kRequestReplyDepth};
  }
  return {};
}

// What writers and readers share: every limit is the class's sample count, as in the Fast DDS
// adapter, so memory stays bounded. The types have no key, so each topic is one instance.
QosPtr CommonQos(const Shape& shape) {
  QosPtr qos(dds_create_qos());
  dds_qset_reliability(qos.get(), DDS_RELIABILITY_RELIABLE, shape.max_blocking);
  dds_qset_durability(qos.get(), shape.durability);
  dds_qset_history(qos.get(), shape.history, shape.samples);
  dds_qset_resource_limits(qos.get(), shape.samples, 1, shape.samples);
  return qos;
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

QosPtr WriterQos(QosClass qos_class, int ingest_history_limit) {
  const Shape shape = ShapeOf(qos_class, ingest_history_limit);
  QosPtr qos = CommonQos(shape);
  // A TRANSIENT_LOCAL writer serves late joiners from its durability_service history, not from
  // its history QoS, and that defaults to KEEP_LAST 1: a late joiner would get one sample. Give
  // it the history's own shape (KEEP_ALL for ingest: until ReleaseHistory replaces the writer).
  if (shape.durability == DDS_DURABILITY_TRANSIENT_LOCAL) {
    dds_qset_durability_service(qos.get(), 0, shape.history, shape.samples, shape.samples, 1,
                                shape.samples);
  }
  // Fast DDS 2.9 reads XCDR1 only; Cyclone picks it for @final types anyway, say so explicitly.
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(qos.get(), 1, &xcdr1);
  return qos;
}

QosPtr ReaderQos(QosClass qos_class, int ingest_history_limit) {
  return CommonQos(ShapeOf(qos_class, ingest_history_limit));
}

}  // namespace placegraph::transport::cyclonedds
