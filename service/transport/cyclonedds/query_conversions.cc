// localize and route requests and replies (see conversions.h); map_query is in
// map_query_conversions.cc.
#include "service/transport/cyclonedds/conversions.h"

namespace placegraph::transport::cyclonedds {
namespace {

// Core and C types name these fields alike, so one copy serves both directions.
template <typename In, typename Out>
Status CopyObservedObject(const In& in, Out& out) {
  out.class_id = in.class_id;
  out.d_e_m = in.d_e_m;
  out.d_n_m = in.d_n_m;
  out.visibility = static_cast<decltype(out.visibility)>(in.visibility);  // char <-> int8_t
  return Status::Ok();
}

template <typename In, typename Out>
void CopyRouteStepNumbers(const In& in, Out& out) {
  out.node_id = in.node_id;
  out.x = in.x;
  out.y = in.y;
  out.length_m = in.length_m;
}

template <typename In, typename Out>
void CopyRouteRequestNumbers(const In& in, Out& out) {
  out.from_id = in.from_id;
  out.to_id = in.to_id;
  out.to_class = in.to_class;
  out.avoid_blocked = in.avoid_blocked;
}

Status HypothesisFromWire(const placegraph_msg_PathHypothesis& in, core::PathHypothesis& out) {
  CopySequence(in.junction_ids, out.junction_ids);
  out.weight = in.weight;
  return Status::Ok();
}

Status RouteStepToWire(const core::RouteStep& in, placegraph_msg_RouteStep& out) {
  PLACEGRAPH_WIRE_CHECK(EnumToWire("RouteStep.kind", in.kind, idl::kNodeKindCount, out.kind));
  PLACEGRAPH_WIRE_CHECK(CopyString("RouteStep.instruction", in.instruction, out.instruction));
  CopyRouteStepNumbers(in, out);
  return Status::Ok();
}

Status RouteStepFromWire(const placegraph_msg_RouteStep& in, core::RouteStep& out) {
  PLACEGRAPH_WIRE_CHECK(EnumFromWire("RouteStep.kind", in.kind, idl::kNodeKindCount, out.kind));
  CopyRouteStepNumbers(in, out);
  out.instruction = FromFixed(in.instruction);
  return Status::Ok();
}

}  // namespace

Status ToWire(const core::LocalizeRequest& in, const Correlation& correlation,
              placegraph_msg_LocalizeRequest& out, WireBuffers& buffers) {
  PLACEGRAPH_WIRE_CHECK(ToWire(correlation, out.header));
  PLACEGRAPH_WIRE_CHECK(CopyString("LocalizeRequest.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("LocalizeRequest.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("LocalizeRequest.steps", in.steps.size(), idl::kMaxSteps));
  out.max_hypotheses = in.max_hypotheses;
  return ConvertToWire(
      "LocalizeRequest.steps", in.steps, out.steps, buffers,
      [&buffers](const core::ObservedStep& step, placegraph_msg_ObservedStep& wire) {
        PLACEGRAPH_WIRE_CHECK(EnumToWire("ObservedStep.junction", step.junction,
                                         idl::kJunctionTypeCount, wire.junction));
        PLACEGRAPH_WIRE_CHECK(
            CheckSequence("ObservedStep.objects", step.objects.size(), idl::kMaxStepObjects));
        wire.turn_rad = step.turn_rad;
        wire.travelled_m = step.travelled_m;
        return ConvertToWire("ObservedStep.objects", step.objects, wire.objects, buffers,
                             CopyObservedObject<core::ObservedObject, placegraph_msg_ObservedObject>);
      });
}

Status FromWire(const placegraph_msg_LocalizeRequest& in, core::LocalizeRequest& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  out.max_hypotheses = in.max_hypotheses;
  return ConvertFromWire(
      "LocalizeRequest.steps", in.steps, out.steps,
      [](const placegraph_msg_ObservedStep& wire, core::ObservedStep& step) {
        PLACEGRAPH_WIRE_CHECK(EnumFromWire("ObservedStep.junction", wire.junction,
                                           idl::kJunctionTypeCount, step.junction));
        step.turn_rad = wire.turn_rad;
        step.travelled_m = wire.travelled_m;
        return ConvertFromWire("ObservedStep.objects", wire.objects, step.objects,
                               CopyObservedObject<placegraph_msg_ObservedObject, core::ObservedObject>);
      });
}

Status ToWire(const core::LocalizeReply& in, const Correlation& correlation,
              placegraph_msg_LocalizeReply& out, WireBuffers& buffers) {
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("LocalizeReply.hypotheses", in.hypotheses.size(), idl::kMaxHypotheses));
  ToWire(in.status, correlation, out.header);
  return ConvertToWire("LocalizeReply.hypotheses", in.hypotheses, out.hypotheses, buffers,
                       [](const core::PathHypothesis& hypothesis, placegraph_msg_PathHypothesis& wire) {
                         PLACEGRAPH_WIRE_CHECK(CheckSequence("PathHypothesis.junction_ids",
                                                             hypothesis.junction_ids.size(),
                                                             idl::kMaxPathJunctions));
                         LendSequence(hypothesis.junction_ids, wire.junction_ids);
                         wire.weight = hypothesis.weight;
                         return Status::Ok();
                       });
}

Status FromWire(const placegraph_msg_LocalizeReply& in, core::LocalizeReply& out) {
  out.status = StatusFromWire(in.header);
  return ConvertFromWire("LocalizeReply.hypotheses", in.hypotheses, out.hypotheses,
                         HypothesisFromWire);
}

Status ToWire(const core::RouteRequest& in, const Correlation& correlation,
              placegraph_msg_RouteRequest& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(ToWire(correlation, out.header));
  PLACEGRAPH_WIRE_CHECK(CopyString("RouteRequest.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("RouteRequest.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("RouteRequest.from_kind", in.from_kind, idl::kNodeKindCount, out.from_kind));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("RouteRequest.to_kind", in.to_kind, idl::kNodeKindCount, out.to_kind));
  CopyRouteRequestNumbers(in, out);
  return Status::Ok();
}

Status FromWire(const placegraph_msg_RouteRequest& in, core::RouteRequest& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("RouteRequest.from_kind", in.from_kind, idl::kNodeKindCount, out.from_kind));
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("RouteRequest.to_kind", in.to_kind, idl::kNodeKindCount, out.to_kind));
  CopyRouteRequestNumbers(in, out);
  return Status::Ok();
}

Status ToWire(const core::RouteReply& in, const Correlation& correlation,
              placegraph_msg_RouteReply& out, WireBuffers& buffers) {
  PLACEGRAPH_WIRE_CHECK(CheckSequence("RouteReply.steps", in.steps.size(), idl::kMaxRouteSteps));
  ToWire(in.status, correlation, out.header);
  out.length_m = in.length_m;
  return ConvertToWire("RouteReply.steps", in.steps, out.steps, buffers, RouteStepToWire);
}

Status FromWire(const placegraph_msg_RouteReply& in, core::RouteReply& out) {
  out.status = StatusFromWire(in.header);
  out.length_m = in.length_m;
  return ConvertFromWire("RouteReply.steps", in.steps, out.steps, RouteStepFromWire);
}

}  // namespace placegraph::transport::cyclonedds
