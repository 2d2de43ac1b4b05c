// Service -> robot topics (acks, rejects, map events) and the request/reply headers.
// Ingest topics are in ingest_conversions.cc, query payloads in query_conversions.cc and
// map_query_conversions.cc.
#include "service/transport/cyclonedds/conversions.h"

namespace placegraph::transport::cyclonedds {
namespace {

// Core and C types name these fields alike, so one copy serves both directions.
template <typename In, typename Out>
void CopyAckNumbers(const In& in, Out& out) {
  out.last_keyframe_id = in.last_keyframe_id;
  out.keyframes_stored = in.keyframes_stored;
}

template <typename In, typename Out>
void CopyMapEventNumbers(const In& in, Out& out) {
  out.sequence_number = in.sequence_number;
  out.entity_id = in.entity_id;
  out.merged_into_id = in.merged_into_id;
}

}  // namespace

Status ToWire(const core::Ack& in, placegraph_msg_Ack& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Ack.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("Ack.robot_id", in.robot_id, out.robot_id));
  CopyAckNumbers(in, out);
  return Status::Ok();
}

Status FromWire(const placegraph_msg_Ack& in, core::Ack& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  CopyAckNumbers(in, out);
  return Status::Ok();
}

Status ToWire(const core::Reject& in, placegraph_msg_Reject& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Reject.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("Reject.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(EnumToWire("Reject.kind", in.kind, idl::kSampleKindCount, out.kind));
  out.sample_id = in.sample_id;
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("Reject.reason", in.reason, core::kRejectReasonCount, out.reason));
  PLACEGRAPH_WIRE_CHECK(CopyString("Reject.message", in.message, out.message));
  return Status::Ok();
}

Status FromWire(const placegraph_msg_Reject& in, core::Reject& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  PLACEGRAPH_WIRE_CHECK(EnumFromWire("Reject.kind", in.kind, idl::kSampleKindCount, out.kind));
  out.sample_id = in.sample_id;
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("Reject.reason", in.reason, core::kRejectReasonCount, out.reason));
  out.message = FromFixed(in.message);
  return Status::Ok();
}

Status ToWire(const core::MapEvent& in, placegraph_msg_MapEvent& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(CopyString("MapEvent.map_id", in.map_id, out.map_id));
  CopyMapEventNumbers(in, out);
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("MapEvent.entity", in.entity, idl::kEntityKindCount, out.entity));
  PLACEGRAPH_WIRE_CHECK(EnumToWire("MapEvent.kind", in.kind, idl::kEventKindCount, out.kind));
  PLACEGRAPH_WIRE_CHECK(CopyString("MapEvent.detail", in.detail, out.detail));
  return Status::Ok();
}

Status FromWire(const placegraph_msg_MapEvent& in, core::MapEvent& out) {
  out.map_id = FromFixed(in.map_id);
  CopyMapEventNumbers(in, out);
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("MapEvent.entity", in.entity, idl::kEntityKindCount, out.entity));
  PLACEGRAPH_WIRE_CHECK(EnumFromWire("MapEvent.kind", in.kind, idl::kEventKindCount, out.kind));
  out.detail = FromFixed(in.detail);
  return Status::Ok();
}

Status ToWire(const Correlation& correlation, placegraph_msg_RequestHeader& out) {
  PLACEGRAPH_WIRE_CHECK(
      CopyString("RequestHeader.client_id", correlation.client_id, out.client_id));
  out.sequence_number = correlation.sequence_number;
  return Status::Ok();
}

Correlation CorrelationOf(const placegraph_msg_RequestHeader& header) {
  return {FromFixed(header.client_id), header.sequence_number};
}

Correlation CorrelationOf(const placegraph_msg_ReplyHeader& header) {
  return {FromFixed(header.client_id), header.sequence_number};
}

void ToWire(const Status& status, const Correlation& correlation,
            placegraph_msg_ReplyHeader& out) {
  // The id came from a request header, so it fits string<64> already.
  CopyString("ReplyHeader.client_id", correlation.client_id, out.client_id);
  out.sequence_number = correlation.sequence_number;
  StatusToWire(status, out);
}

}  // namespace placegraph::transport::cyclonedds
