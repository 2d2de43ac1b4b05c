// Robot -> service topics: keyframes, detections, scans, loop closures (see conversions.h).
#include "service/transport/cyclonedds/conversions.h"

namespace placegraph::transport::cyclonedds {
namespace {

// Core and C types name these fields alike, so one copy serves both directions.
template <typename In, typename Out>
Status CopyDetection(const In& in, Out& out) {
  out.class_id = in.class_id;
  out.confidence = in.confidence;
  out.bbox_cx = in.bbox_cx;
  out.bbox_cy = in.bbox_cy;
  out.bbox_w = in.bbox_w;
  out.bbox_h = in.bbox_h;
  out.bearing_rad = in.bearing_rad;
  return Status::Ok();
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

Status ToWire(const core::Keyframe& in, placegraph_msg_Keyframe& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Keyframe.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("Keyframe.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("Keyframe.landmark_ids", in.landmark_ids.size(), idl::kMaxLandmarks));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("Keyframe.descriptors", in.descriptors.size(), idl::kMaxDescriptorBytes));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("Keyframe.tracking", in.tracking, idl::kTrackingStateCount, out.tracking));
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  PoseToWire(in.pose, out.pose);
  LendSequence(in.landmark_ids, out.landmark_ids);
  LendSequence(in.descriptors, out.descriptors);
  return Status::Ok();
}

Status FromWire(const placegraph_msg_Keyframe& in, core::Keyframe& out) {
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("Keyframe.tracking", in.tracking, idl::kTrackingStateCount, out.tracking));
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  out.pose = PoseFromWire(in.pose);
  CopySequence(in.landmark_ids, out.landmark_ids);
  CopySequence(in.descriptors, out.descriptors);
  return Status::Ok();
}

Status ToWire(const core::DetectionSet& in, placegraph_msg_DetectionSet& out,
              WireBuffers& buffers) {
  PLACEGRAPH_WIRE_CHECK(CopyString("DetectionSet.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("DetectionSet.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("DetectionSet.detections", in.detections.size(), idl::kMaxDetections));
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  return ConvertToWire("DetectionSet.detections", in.detections, out.detections, buffers,
                       CopyDetection<core::Detection, placegraph_msg_Detection>);
}

Status FromWire(const placegraph_msg_DetectionSet& in, core::DetectionSet& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  out.keyframe_id = in.keyframe_id;
  out.stamp_ns = in.stamp_ns;
  return ConvertFromWire("DetectionSet.detections", in.detections, out.detections,
                         CopyDetection<placegraph_msg_Detection, core::Detection>);
}

Status ToWire(const core::Scan& in, placegraph_msg_Scan& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Scan.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("Scan.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("Scan.ranges_m", in.ranges_m.size(), idl::kMaxBeams));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("Scan.qualities", in.qualities.size(), idl::kMaxBeams));
  CopyScanNumbers(in, out);
  PoseToWire(in.pose, out.pose);
  LendSequence(in.ranges_m, out.ranges_m);
  LendSequence(in.qualities, out.qualities);
  return Status::Ok();
}

Status FromWire(const placegraph_msg_Scan& in, core::Scan& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  CopyScanNumbers(in, out);
  out.pose = PoseFromWire(in.pose);
  CopySequence(in.ranges_m, out.ranges_m);
  CopySequence(in.qualities, out.qualities);
  return Status::Ok();
}

Status ToWire(const core::LoopClosure& in, placegraph_msg_LoopClosure& out, WireBuffers&) {
  PLACEGRAPH_WIRE_CHECK(CopyString("LoopClosure.map_id", in.map_id, out.map_id));
  PLACEGRAPH_WIRE_CHECK(CopyString("LoopClosure.robot_id", in.robot_id, out.robot_id));
  PLACEGRAPH_WIRE_CHECK(
      CopyString("LoopClosure.matched_robot_id", in.matched_robot_id, out.matched_robot_id));
  out.keyframe_id = in.keyframe_id;
  out.matched_keyframe_id = in.matched_keyframe_id;
  PoseToWire(in.relative_pose, out.relative_pose);
  out.score = in.score;
  return Status::Ok();
}

Status FromWire(const placegraph_msg_LoopClosure& in, core::LoopClosure& out) {
  out.map_id = FromFixed(in.map_id);
  out.robot_id = FromFixed(in.robot_id);
  out.matched_robot_id = FromFixed(in.matched_robot_id);
  out.keyframe_id = in.keyframe_id;
  out.matched_keyframe_id = in.matched_keyframe_id;
  out.relative_pose = PoseFromWire(in.relative_pose);
  out.score = in.score;
  return Status::Ok();
}

}  // namespace placegraph::transport::cyclonedds
