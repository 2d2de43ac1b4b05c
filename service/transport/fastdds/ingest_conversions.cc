// Robot -> service topics: keyframes, detections, scans, loop closures (see conversions.h).
#include "service/transport/fastdds/conversions.h"
#include "service/transport/fastdds/wire_fields.h"

namespace placegraph::transport::fastdds {
namespace {

// The bounds of idl/placegraph.idl (wire_bounds.h).
using namespace idl;

msg::Detection DetectionToWire(const core::Detection& in) {
  msg::Detection out;
  out.class_id(in.class_id);
  out.confidence(in.confidence);
  out.bbox_cx(in.bbox_cx);
  out.bbox_cy(in.bbox_cy);
  out.bbox_w(in.bbox_w);
  out.bbox_h(in.bbox_h);
  out.bearing_rad(in.bearing_rad);
  return out;
}

core::Detection DetectionFromWire(const msg::Detection& in) {
  core::Detection out;
  out.class_id = in.class_id();
  out.confidence = in.confidence();
  out.bbox_cx = in.bbox_cx();
  out.bbox_cy = in.bbox_cy();
  out.bbox_w = in.bbox_w();
  out.bbox_h = in.bbox_h();
  out.bearing_rad = in.bearing_rad();
  return out;
}

}  // namespace

Status ToWire(const core::Keyframe& in, msg::Keyframe& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Keyframe.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("Keyframe.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("Keyframe.landmark_ids", in.landmark_ids.size(), kMaxLandmarks));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("Keyframe.descriptors", in.descriptors.size(), kMaxDescriptorBytes));
  PLACEGRAPH_WIRE_CHECK(
      EnumToWire("Keyframe.tracking", in.tracking, kTrackingStateCount, out.tracking()));
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  PoseToWire(in.pose, out.pose());
  out.landmark_ids(in.landmark_ids);
  out.descriptors(in.descriptors);
  return Status::Ok();
}

Status FromWire(const msg::Keyframe& in, core::Keyframe& out) {
  PLACEGRAPH_WIRE_CHECK(
      EnumFromWire("Keyframe.tracking", in.tracking(), kTrackingStateCount, out.tracking));
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose = PoseFromWire(in.pose());
  out.landmark_ids = in.landmark_ids();
  out.descriptors = in.descriptors();
  return Status::Ok();
}

Status ToWire(const core::DetectionSet& in, msg::DetectionSet& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("DetectionSet.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("DetectionSet.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(
      CheckSequence("DetectionSet.detections", in.detections.size(), kMaxDetections));
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  out.detections().clear();
  out.detections().reserve(in.detections.size());
  for (const core::Detection& detection : in.detections) {
    out.detections().push_back(DetectionToWire(detection));
  }
  return Status::Ok();
}

Status FromWire(const msg::DetectionSet& in, core::DetectionSet& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.detections.clear();
  out.detections.reserve(in.detections().size());
  for (const msg::Detection& detection : in.detections()) {
    out.detections.push_back(DetectionFromWire(detection));
  }
  return Status::Ok();
}

Status ToWire(const core::Scan& in, msg::Scan& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("Scan.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("Scan.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("Scan.ranges_m", in.ranges_m.size(), kMaxBeams));
  PLACEGRAPH_WIRE_CHECK(CheckSequence("Scan.qualities", in.qualities.size(), kMaxBeams));
  out.scan_id(in.scan_id);
  out.keyframe_id(in.keyframe_id);
  out.stamp_ns(in.stamp_ns);
  PoseToWire(in.pose, out.pose());
  out.angle_min_rad(in.angle_min_rad);
  out.angle_increment_rad(in.angle_increment_rad);
  out.range_max_m(in.range_max_m);
  out.ranges_m(in.ranges_m);
  out.qualities(in.qualities);
  return Status::Ok();
}

Status FromWire(const msg::Scan& in, core::Scan& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.scan_id = in.scan_id();
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose = PoseFromWire(in.pose());
  out.angle_min_rad = in.angle_min_rad();
  out.angle_increment_rad = in.angle_increment_rad();
  out.range_max_m = in.range_max_m();
  out.ranges_m = in.ranges_m();
  out.qualities = in.qualities();
  return Status::Ok();
}

Status ToWire(const core::LoopClosure& in, msg::LoopClosure& out) {
  PLACEGRAPH_WIRE_CHECK(CopyString("LoopClosure.map_id", in.map_id, out.map_id()));
  PLACEGRAPH_WIRE_CHECK(CopyString("LoopClosure.robot_id", in.robot_id, out.robot_id()));
  PLACEGRAPH_WIRE_CHECK(
      CopyString("LoopClosure.matched_robot_id", in.matched_robot_id, out.matched_robot_id()));
  out.keyframe_id(in.keyframe_id);
  out.matched_keyframe_id(in.matched_keyframe_id);
  PoseToWire(in.relative_pose, out.relative_pose());
  out.score(in.score);
  return Status::Ok();
}

Status FromWire(const msg::LoopClosure& in, core::LoopClosure& out) {
  out.map_id = FromFixed(in.map_id());
  out.robot_id = FromFixed(in.robot_id());
  out.matched_robot_id = FromFixed(in.matched_robot_id());
  out.keyframe_id = in.keyframe_id();
  out.matched_keyframe_id = in.matched_keyframe_id();
  out.relative_pose = PoseFromWire(in.relative_pose());
  out.score = in.score();
  return Status::Ok();
}

}  // namespace placegraph::transport::fastdds
