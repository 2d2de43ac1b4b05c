#include "service/transport/fastdds/conversions.h"

#include <string>

#include "service/transport/fastdds/wire_fields.h"

namespace placegraph::transport::fastdds {
using namespace wire;

void ToWire(const core::Keyframe& in, msg::Keyframe& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  ToWire(in.pose, out.pose());
  out.tracking(static_cast<msg::TrackingState>(in.tracking));
  out.landmark_ids(in.landmark_ids);
  out.descriptors(in.descriptors);
}

void FromWire(const msg::Keyframe& in, core::Keyframe& out) {
  out.map_id = Text(in.map_id());
  out.robot_id = Text(in.robot_id());
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose = FromWire(in.pose());
  out.tracking = Enum<core::TrackingState>(in.tracking());
  out.landmark_ids = in.landmark_ids();
  out.descriptors = in.descriptors();
}

void ToWire(const core::DetectionSet& in, msg::DetectionSet& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  CopyEach(in.detections, out.detections(), [](const core::Detection& d, msg::Detection& w) {
    w.class_id(d.class_id);
    w.confidence(d.confidence);
    w.bbox_cx(d.bbox_cx);
    w.bbox_cy(d.bbox_cy);
    w.bbox_w(d.bbox_w);
    w.bbox_h(d.bbox_h);
    w.bearing_rad(d.bearing_rad);
  });
}

void FromWire(const msg::DetectionSet& in, core::DetectionSet& out) {
  out.map_id = Text(in.map_id());
  out.robot_id = Text(in.robot_id());
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  CopyEach(in.detections(), out.detections, [](const msg::Detection& w, core::Detection& d) {
    d = {w.class_id(), w.confidence(), w.bbox_cx(), w.bbox_cy(),
         w.bbox_w(),   w.bbox_h(),     w.bearing_rad()};
  });
}

void ToWire(const core::Scan& in, msg::Scan& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.scan_id(in.scan_id);
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  ToWire(in.pose, out.pose());
  out.angle_min_rad(in.angle_min_rad);
  out.angle_increment_rad(in.angle_increment_rad);
  out.range_max_m(in.range_max_m);
  out.ranges_m(in.ranges_m);
  out.qualities(in.qualities);
}

void FromWire(const msg::Scan& in, core::Scan& out) {
  out.map_id = Text(in.map_id());
  out.robot_id = Text(in.robot_id());
  out.scan_id = in.scan_id();
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose = FromWire(in.pose());
  out.angle_min_rad = in.angle_min_rad();
  out.angle_increment_rad = in.angle_increment_rad();
  out.range_max_m = in.range_max_m();
  out.ranges_m = in.ranges_m();
  out.qualities = in.qualities();
}

void ToWire(const core::LoopClosure& in, msg::LoopClosure& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.keyframe_id(in.keyframe_id);
  out.matched_robot_id() = in.matched_robot_id;
  out.matched_keyframe_id(in.matched_keyframe_id);
  ToWire(in.relative_pose, out.relative_pose());
  out.score(in.score);
}

void FromWire(const msg::LoopClosure& in, core::LoopClosure& out) {
  out.map_id = Text(in.map_id());
  out.robot_id = Text(in.robot_id());
  out.keyframe_id = in.keyframe_id();
  out.matched_robot_id = Text(in.matched_robot_id());
  out.matched_keyframe_id = in.matched_keyframe_id();
  out.relative_pose = FromWire(in.relative_pose());
  out.score = in.score();
}

void ToWire(const core::CategoryVector& in, msg::CategoryVector& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  out.probabilities(in.probabilities);
}

void FromWire(const msg::CategoryVector& in, core::CategoryVector& out) {
  out.map_id = Text(in.map_id());
  out.robot_id = Text(in.robot_id());
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.probabilities = in.probabilities();
}

void ToWire(const core::Ack& in, msg::Ack& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.last_keyframe_id(in.last_keyframe_id);
  out.keyframes_stored(in.keyframes_stored);
}

void FromWire(const msg::Ack& in, core::Ack& out) {
  out = {Text(in.map_id()), Text(in.robot_id()), in.last_keyframe_id(), in.keyframes_stored()};
}

void ToWire(const core::Reject& in, msg::Reject& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.kind(static_cast<msg::SampleKind>(in.kind));
  out.sample_id(in.sample_id);
  out.reason(static_cast<msg::RejectReason>(in.reason));
  out.message() = in.message;
}

void FromWire(const msg::Reject& in, core::Reject& out) {
  out = {Text(in.map_id()), Text(in.robot_id()), Enum<core::SampleKind>(in.kind()),
         in.sample_id(),    Enum<core::RejectReason>(in.reason()), Text(in.message())};
}

void ToWire(const core::EdgeStateReport& in, msg::EdgeStateReport& out) {
  out.map_id() = in.map_id;
  out.robot_id() = in.robot_id;
  out.edge_id(in.edge_id);
  out.blocked(in.blocked);
  out.reason() = in.reason;
  out.stamp_ns(in.stamp_ns);
}

void FromWire(const msg::EdgeStateReport& in, core::EdgeStateReport& out) {
  out = {Text(in.map_id()), Text(in.robot_id()), in.edge_id(), in.blocked(), Text(in.reason()), in.stamp_ns()};
}

void ToWire(const core::MapEvent& in, msg::MapEvent& out) {
  out.map_id() = in.map_id;
  out.sequence_number(in.sequence_number);
  out.entity(static_cast<msg::EntityKind>(in.entity));
  out.entity_id(in.entity_id);
  out.kind(static_cast<msg::EventKind>(in.kind));
  out.merged_into_id(in.merged_into_id);
  out.detail() = in.detail;
}

void FromWire(const msg::MapEvent& in, core::MapEvent& out) {
  out = {Text(in.map_id()),  in.sequence_number(), Enum<core::EntityKind>(in.entity()),
         in.entity_id(),     Enum<core::EventKind>(in.kind()), in.merged_into_id(),
         Text(in.detail())};
}

void ToWire(const Correlation& correlation, msg::RequestHeader& out) {
  out.client_id() = correlation.client_id;
  out.sequence_number(correlation.sequence_number);
}

void ToWire(const Status& status, const Correlation& correlation, msg::ReplyHeader& out) {
  // The id came from a request header, so it fits string<64> already.
  out.client_id() = correlation.client_id;
  out.sequence_number(correlation.sequence_number);
  // The core and wire error codes are the same list (status.h says so).
  out.error(static_cast<msg::ErrorCode>(status.code()));
  out.message() = ReplyMessageOf(status);
}

Correlation CorrelationOf(const msg::RequestHeader& header) {
  return {Text(header.client_id()), header.sequence_number()};
}

Correlation CorrelationOf(const msg::ReplyHeader& header) {
  return {Text(header.client_id()), header.sequence_number()};
}

Status StatusFromWire(const msg::ReplyHeader& in) {
  return ReplyStatusOf(static_cast<uint32_t>(in.error()), Text(in.message()));
}

}  // namespace placegraph::transport::fastdds
