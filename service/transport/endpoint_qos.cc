#include "service/transport/endpoint_qos.h"

namespace placegraph::transport {
namespace {

constexpr int32_t kFeedbackDepth = 1000;
constexpr int32_t kMapEventsDepth = 10000;
constexpr int32_t kRequestReplyDepth = 100;

}  // namespace

QosClass QosClassOf(Topic topic) {
  switch (topic) {
    case Topic::kKeyframes:
    case Topic::kDetections:
    case Topic::kScans:
    case Topic::kLoopClosures:
    case Topic::kEdgeStates:
    case Topic::kCategoryVectors:
      return QosClass::kIngest;
    case Topic::kAcks:
    case Topic::kRejects:
      return QosClass::kFeedback;
    case Topic::kMapEvents:
      return QosClass::kMapEvents;
  }
  return QosClass::kFeedback;
}

EndpointQos QosOf(QosClass qos_class, int ingest_history_limit) {
  EndpointQos qos;
  qos.qos_class = qos_class;
  switch (qos_class) {
    case QosClass::kIngest:
      qos.transient_local = true;
      qos.keep_all = true;
      qos.samples = ingest_history_limit;
      break;
    case QosClass::kFeedback:
      qos.samples = kFeedbackDepth;
      break;
    case QosClass::kMapEvents:
      qos.transient_local = true;
      qos.samples = kMapEventsDepth;
      break;
    case QosClass::kRequestReply:
      qos.samples = kRequestReplyDepth;
      break;
  }
  return qos;
}

}  // namespace placegraph::transport
