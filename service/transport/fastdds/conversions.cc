// Service -> robot topics (acks, rejects, map events) and the request/reply headers.
// Ingest topics are in ingest_conversions.cc, query payloads in query_conversions.cc.
#include "service/transport/fastdds/conversions.h"

#include "service/transport/fastdds/wire_fields.h"

namespace placegraph::transport::fastdds {

Status ToWire(const core::Ack& in, msg::Ack& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Ack.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("Ack.robot_id", in.robot_id, out.robot_id()));
  out.last_keyframe_id(in.last_keyframe_id);
  out.keyframes_stored(in.keyframes_stored);
  return Status::Ok();
}

Status FromWire(const msg::Ack& in, core::Ack& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.last_keyframe_id = in.last_keyframe_id();
  out.keyframes_stored = in.keyframes_stored();
  return Status::Ok();
}

Status ToWire(const core::Reject& in, msg::Reject& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Reject.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("Reject.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(EnumToWire("Reject.kind", in.kind, kSampleKindCount, out.kind()));
  out.sample_id(in.sample_id);
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("Reject.reason", in.reason, core::kRejectReasonCount, out.reason()));
  PLACEGRAPH_WIRE_CHECK(CopyString("Reject.message", in.message, out.message()));
  return Status::Ok();
}

Status FromWire(const msg::Reject& in, core::Reject& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  PLACEGRAPH_WIRE_CHECK(EnumFromWire("Reject.kind", in.kind(), kSampleKindCount, out.kind));
  out.sample_id = in.sample_id();
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("Reject.reason", in.reason(), core::kRejectReasonCount, out.reason));
  out.message = FromFixed(in.message());
  return Status::Ok();
}

Status ToWire(const core::MapEvent& in, msg::MapEvent& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("MapEvent.map_id", in.map_id, out.map_id()));
  out.sequence_number(in.sequence_number);
  PLACEGRAPH_WIRE_CHECK(EnumToWire("MapEvent.entity", in.entity, kEntityKindCount, out.entity()));
  out.entity_id(in.entity_id);
  PLACEGRAPH_WIRE_CHECK(EnumToWire("MapEvent.kind", in.kind, kEventKindCount, out.kind()));
  out.merged_into_id(in.merged_into_id);
  PLACEGRAPH_WIRE_CHECK(CopyString("MapEvent.detail", in.detail, out.detail()));
  return Status::Ok();
}

Status FromWire(const msg::MapEvent& in, core::MapEvent& out) {
  out.map_id = FromFixed(in.map_id());
  out.sequence_number = in.sequence_number();
  PLACEGRAPH_WIRE_CHECK(EnumFromWire("MapEvent.entity", in.entity(), kEntityKindCount, out.entity));
  out.entity_id = in.entity_id();
  PLACEGRAPH_WIRE_CHECK(EnumFromWire("MapEvent.kind", in.kind(), kEventKindCount, out.kind));
  out.merged_into_id = in.merged_into_id();
  out.detail = FromFixed(in.detail());
  return Status::Ok();
}

Status ToWire(const Correlation& correlation, msg::RequestHeader& out) {
  PLACEGRAPH_WIRE_CHECK(
      CopyString("RequestHeader.client_id", correlation.client_id, out.client_id()));
  out.sequence_number(correlation.sequence_number);
  return Status::Ok();
}

Correlation CorrelationOf(const msg::RequestHeader& header) {
  return {FromFixed(header.client_id()), header.sequence_number()};
}

Correlation CorrelationOf(const msg::ReplyHeader& header) {
  return {FromFixed(header.client_id()), header.sequence_number()};
}

void ToWire(const Status& status, const Correlation& correlation, msg::ReplyHeader& out) {
  // The id came from a request header, so it fits string<64> already.
  out.client_id() = correlation.client_id;
  out.sequence_number(correlation.sequence_number);
  StatusToWire(status, out);
}

}  // namespace placegraph::transport::fastdds
