// The topics' conversions (conversions.h): robot -> service ingest, service -> robot feedback.
#include "service/transport/cyclonedds/conversions.h"
#include "service/transport/cyclonedds/wire_fields.h"

namespace placegraph::transport::cyclonedds {
namespace {

using namespace wire;

// Core and C types name these fields alike, so one copy serves both directions.
template <typename In, typename Out>
void CopyDetection(const In& in, Out& out) {
  out.class_id = in.class_id;
  out.confidence = in.confidence;
  out.bbox_cx = in.bbox_cx;
  out.bbox_cy = in.bbox_cy;
  out.bbox_w = in.bbox_w;
  out.bbox_h = in.bbox_h;
  out.bearing_rad = in.bearing_rad;
}

template <typename In, typename Out>
void CopyScanNumbers(const In& in, Out& out) {
  out.scan_id = in.scan_id;
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  out.angle_min_rad = in.angle_min_rad;
  out.angle_increment_rad = in.angle_increment_rad;
  out.range_max_m = in.range_max_m;
}

}  // namespace

void ToWire(const core::Keyframe& in, placegraph_msg_Keyframe& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  ToWire(in.pose, out.pose);
  out.tracking = ToEnum<placegraph_msg_TrackingState>(in.tracking);
  Lend(in.landmark_ids, out.landmark_ids);
  Lend(in.descriptors, out.descriptors);
}

void FromWire(const placegraph_msg_Keyframe& in, core::Keyframe& out) {
  out.map_id = SampleText(in.map_id);
  out.robot_id = SampleText(in.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  out.pose = FromWire(in.pose);
  out.tracking = Enum<core::TrackingState>(in.tracking);
  Copy(in.landmark_ids, out.landmark_ids);
  Copy(in.descriptors, out.descriptors);
}

void ToWire(const core::DetectionSet& in, placegraph_msg_DetectionSet& out, WireBuffers& buffers) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  ToWireEach(in.detections, out.detections, buffers,
             CopyDetection<core::Detection, placegraph_msg_Detection>);
}

void FromWire(const placegraph_msg_DetectionSet& in, core::DetectionSet& out) {
  out.map_id = SampleText(in.map_id);
  out.robot_id = SampleText(in.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  FromWireEach(in.detections, out.detections,
               CopyDetection<placegraph_msg_Detection, core::Detection>);
}

void ToWire(const core::Scan& in, placegraph_msg_Scan& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  CopyScanNumbers(in, out);
  ToWire(in.pose, out.pose);
  Lend(in.ranges_m, out.ranges_m);
  Lend(in.qualities, out.qualities);
}

void FromWire(const placegraph_msg_Scan& in, core::Scan& out) {
  out.map_id = SampleText(in.map_id);
  out.robot_id = SampleText(in.robot_id);
  CopyScanNumbers(in, out);
  out.pose = FromWire(in.pose);
  Copy(in.ranges_m, out.ranges_m);
  Copy(in.qualities, out.qualities);
}

void ToWire(const core::LoopClosure& in, placegraph_msg_LoopClosure& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  CopyString(in.matched_robot_id, out.matched_robot_id);
  out.keyframe_id = in.keyframe_id;
  out.matched_keyframe_id = in.matched_keyframe_id;
  ToWire(in.relative_pose, out.relative_pose);
  out.score = in.score;
}

void FromWire(const placegraph_msg_LoopClosure& in, core::LoopClosure& out) {
  out = {SampleText(in.map_id),          SampleText(in.robot_id),      in.keyframe_id,
         SampleText(in.matched_robot_id), in.matched_keyframe_id, FromWire(in.relative_pose),
         in.score};
}

void ToWire(const core::CategoryVector& in, placegraph_msg_CategoryVector& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  Lend(in.probabilities, out.probabilities);
}

void FromWire(const placegraph_msg_CategoryVector& in, core::CategoryVector& out) {
  out.map_id = SampleText(in.map_id);
  out.robot_id = SampleText(in.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  Copy(in.probabilities, out.probabilities);
}

void ToWire(const core::Ack& in, placegraph_msg_Ack& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.last_keyframe_id = in.last_keyframe_id;
  out.keyframes_stored = in.keyframes_stored;
}

void FromWire(const placegraph_msg_Ack& in, core::Ack& out) {
  out = {SampleText(in.map_id), SampleText(in.robot_id), in.last_keyframe_id, in.keyframes_stored};
}

void ToWire(const core::Reject& in, placegraph_msg_Reject& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.kind = ToEnum<placegraph_msg_SampleKind>(in.kind);
  out.sample_id = in.sample_id;
  out.reason = ToEnum<placegraph_msg_RejectReason>(in.reason);
  CopyString(in.message, out.message);
}

void FromWire(const placegraph_msg_Reject& in, core::Reject& out) {
  out = {SampleText(in.map_id), SampleText(in.robot_id), Enum<core::SampleKind>(in.kind), in.sample_id,
         Enum<core::RejectReason>(in.reason), SampleText(in.message)};
}

void ToWire(const core::MapEvent& in, placegraph_msg_MapEvent& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  out.sequence_number = in.sequence_number;
  out.entity = ToEnum<placegraph_msg_EntityKind>(in.entity);
  out.entity_id = in.entity_id;
  out.kind = ToEnum<placegraph_msg_EventKind>(in.kind);
  out.merged_into_id = in.merged_into_id;
  CopyString(in.detail, out.detail);
}

void FromWire(const placegraph_msg_MapEvent& in, core::MapEvent& out) {
  out = {SampleText(in.map_id), in.sequence_number, Enum<core::EntityKind>(in.entity), in.entity_id,
         Enum<core::EventKind>(in.kind), in.merged_into_id, SampleText(in.detail)};
}

void ToWire(const core::EdgeStateReport& in, placegraph_msg_EdgeStateReport& out, WireBuffers&) {
  CopyString(in.map_id, out.map_id);
  CopyString(in.robot_id, out.robot_id);
  out.edge_id = in.edge_id;
  out.blocked = in.blocked;
  CopyString(in.reason, out.reason);
  out.stamp_ns = in.stamp_ns;
}

void FromWire(const placegraph_msg_EdgeStateReport& in, core::EdgeStateReport& out) {
  out = {SampleText(in.map_id), SampleText(in.robot_id), in.edge_id, in.blocked, SampleText(in.reason), in.stamp_ns};
}

}  // namespace placegraph::transport::cyclonedds
