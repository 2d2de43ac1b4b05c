// localize and route requests and replies (see conversions.h); map_query is in
// map_query_conversions.cc.
#include "service/transport/fastdds/conversions.h"
#include "service/transport/fastdds/wire_fields.h"

namespace placegraph::transport::fastdds {
namespace {

// The bounds of idl/placegraph.idl (wire_bounds.h).
using namespace idl;

Status ObservedObjectToWire(const core::ObservedObject& in, msg::ObservedObject& out) {
  out.class_id(in.class_id);
  out.d_e_m(in.d_e_m);
  out.d_n_m(in.d_n_m);
  out.visibility(static_cast<char>(in.visibility));
  return Status::Ok();
}

Status ObservedObjectFromWire(const msg::ObservedObject& in, core::ObservedObject& out) {
  out.class_id = in.class_id();
  out.d_e_m = in.d_e_m();
  out.d_n_m = in.d_n_m();
  out.visibility = static_cast<int8_t>(in.visibility());
  return Status::Ok();
}

Status ObservedStepToWire(const core::ObservedStep& in, msg::ObservedStep& out) {
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("ObservedStep.junction", in.junction, kJunctionTypeCount, out.junction()));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("ObservedStep.objects", in.objects.size(), kMaxStepObjects));
  out.turn_rad(in.turn_rad);
  out.travelled_m(in.travelled_m);
  return ConvertSequence("ObservedStep.objects", in.objects, out.objects(), ObservedObjectToWire);
}

Status ObservedStepFromWire(const msg::ObservedStep& in, core::ObservedStep& out) {
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("ObservedStep.junction", in.junction(), kJunctionTypeCount, out.junction));
  out.turn_rad = in.turn_rad();
  out.travelled_m = in.travelled_m();
  return ConvertSequence("ObservedStep.objects", in.objects(), out.objects, ObservedObjectFromWire);
}

Status HypothesisToWire(const core::PathHypothesis& in, msg::PathHypothesis& out) {
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("PathHypothesis.junction_ids", in.junction_ids.size(), kMaxPathJunctions));
  out.junction_ids(in.junction_ids);
  out.weight(in.weight);
  return Status::Ok();
}

Status HypothesisFromWire(const msg::PathHypothesis& in, core::PathHypothesis& out) {
  out.junction_ids = in.junction_ids();
  out.weight = in.weight();
  return Status::Ok();
}

Status RouteStepToWire(const core::RouteStep& in, msg::RouteStep& out) {
  PLACEGRAPH_WIRE_CHECK(EnumToWire("RouteStep.kind", in.kind, kNodeKindCount, out.kind()));
  PLACEGRAPH_WIRE_CHECK(CopyString("RouteStep.instruction", in.instruction, out.instruction()));
  out.node_id(in.node_id);
  out.x(in.x);
  out.y(in.y);
  out.length_m(in.length_m);
  return Status::Ok();
}

Status RouteStepFromWire(const msg::RouteStep& in, core::RouteStep& out) {
  PLACEGRAPH_WIRE_CHECK(EnumFromWire("RouteStep.kind", in.kind(), kNodeKindCount, out.kind));
  out.node_id = in.node_id();
  out.x = in.x();
  out.y = in.y();
  out.length_m = in.length_m();
  out.instruction = FromFixed(in.instruction());
  return Status::Ok();
}

}  // namespace

Status ToWire(const core::LocalizeRequest& in, const Correlation& correlation,
              msg::LocalizeRequest& out) {
  PLACEGRAPH_WIRE_CHECK(ToWire(correlation, out.header()));
  PLACEGRAPH_WIRE_CHECK(CopyString("LocalizeRequest.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("LocalizeRequest.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("LocalizeRequest.steps", in.steps.size(), kMaxSteps));
  out.max_hypotheses(in.max_hypotheses);
  return ConvertSequence("LocalizeRequest.steps", in.steps, out.steps(), ObservedStepToWire);
}

Status FromWire(const msg::LocalizeRequest& in, core::LocalizeRequest& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.max_hypotheses = in.max_hypotheses();
  return ConvertSequence("LocalizeRequest.steps", in.steps(), out.steps, ObservedStepFromWire);
}

Status ToWire(const core::LocalizeReply& in, const Correlation& correlation,
              msg::LocalizeReply& out) {
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("LocalizeReply.hypotheses", in.hypotheses.size(), kMaxHypotheses));
  ToWire(in.status, correlation, out.header());
  return ConvertSequence("LocalizeReply.hypotheses", in.hypotheses, out.hypotheses(),
                         HypothesisToWire);
}

Status FromWire(const msg::LocalizeReply& in, core::LocalizeReply& out) {
  out.status = StatusFromWire(in.header());
  return ConvertSequence("LocalizeReply.hypotheses", in.hypotheses(), out.hypotheses,
                         HypothesisFromWire);
}

Status ToWire(const core::RouteRequest& in, const Correlation& correlation,
              msg::RouteRequest& out) {
  PLACEGRAPH_WIRE_CHECK(ToWire(correlation, out.header()));
  PLACEGRAPH_WIRE_CHECK(CopyString("RouteRequest.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("RouteRequest.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("RouteRequest.from_kind", in.from_kind, kNodeKindCount, out.from_kind()));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("RouteRequest.to_kind", in.to_kind, kNodeKindCount, out.to_kind()));
  out.from_id(in.from_id);
  out.to_id(in.to_id);
  out.to_class(in.to_class);
  out.avoid_blocked(in.avoid_blocked);
  return Status::Ok();
}

Status FromWire(const msg::RouteRequest& in, core::RouteRequest& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("RouteRequest.from_kind", in.from_kind(), kNodeKindCount, out.from_kind));
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("RouteRequest.to_kind", in.to_kind(), kNodeKindCount, out.to_kind));
  out.from_id = in.from_id();
  out.to_id = in.to_id();
  out.to_class = in.to_class();
  out.avoid_blocked = in.avoid_blocked();
  return Status::Ok();
}

Status ToWire(const core::RouteReply& in, const Correlation& correlation, msg::RouteReply& out) {
  PLACEGRAPH_WIRE_CHECK(CheckSequence("RouteReply.steps", in.steps.size(), kMaxRouteSteps));
  ToWire(in.status, correlation, out.header());
  out.length_m(in.length_m);
  return ConvertSequence("RouteReply.steps", in.steps, out.steps(), RouteStepToWire);
}

Status FromWire(const msg::RouteReply& in, core::RouteReply& out) {
  out.status = StatusFromWire(in.header());
  out.length_m = in.length_m();
  return ConvertSequence("RouteReply.steps", in.steps(), out.steps, RouteStepFromWire);
}

}  // namespace placegraph::transport::fastdds
