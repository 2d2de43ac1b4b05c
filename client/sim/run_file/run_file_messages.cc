#include "client/sim/run_file/run_file_codec.h"

#include <limits>

namespace placegraph::sim::run_file {
namespace {

void KeyframeToProto(const core::Keyframe& in, proto::Keyframe* out) {
  out->set_map_id(in.map_id);
  out->set_robot_id(in.robot_id);
  out->set_keyframe_id(in.keyframe_id);
  out->set_stamp_ns(in.stamp_ns);
  ToProto(in.pose, out->mutable_pose());
  out->set_tracking(static_cast<proto::TrackingState>(in.tracking));
  out->mutable_landmark_ids()->Add(in.landmark_ids.begin(), in.landmark_ids.end());
  out->set_descriptors(std::string(in.descriptors.begin(), in.descriptors.end()));
}

Result<core::Keyframe> KeyframeFromProto(const proto::Keyframe& in) {
  core::Keyframe out;
  out.map_id = in.map_id();
  out.robot_id = in.robot_id();
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose = FromProto(in.pose());
  switch (in.tracking()) {
    case proto::TRACKING_OK: out.tracking = core::TrackingState::kOk; break;
    case proto::TRACKING_LOST: out.tracking = core::TrackingState::kLost; break;
    case proto::TRACKING_RELOCALIZED: out.tracking = core::TrackingState::kRelocalized; break;
    default: return InvalidArgument("keyframe " + std::to_string(in.keyframe_id()) + ": unknown tracking state");
  }
  out.landmark_ids.assign(in.landmark_ids().begin(), in.landmark_ids().end());
  out.descriptors.assign(in.descriptors().begin(), in.descriptors().end());
  if (!out.descriptors.empty() && out.descriptors.size() != out.landmark_ids.size() * core::kDescriptorBytes) {
    return InvalidArgument("keyframe " + std::to_string(in.keyframe_id()) + ": " +
                           std::to_string(out.descriptors.size()) + " descriptor bytes for " +
                           std::to_string(out.landmark_ids.size()) + " landmarks");
  }
  return out;
}

void DetectionsToProto(const core::DetectionSet& in, proto::DetectionSet* out) {
  out->set_map_id(in.map_id);
  out->set_robot_id(in.robot_id);
  out->set_keyframe_id(in.keyframe_id);
  out->set_stamp_ns(in.stamp_ns);
  for (const core::Detection& d : in.detections) {
    proto::Detection* p = out->add_detections();
    p->set_class_id(d.class_id);
    p->set_confidence(d.confidence);
    p->set_bbox_cx(d.bbox_cx);
    p->set_bbox_cy(d.bbox_cy);
    p->set_bbox_w(d.bbox_w);
    p->set_bbox_h(d.bbox_h);
    p->set_bearing_rad(d.bearing_rad);
  }
}

Result<core::DetectionSet> DetectionsFromProto(const proto::DetectionSet& in) {
  core::DetectionSet out;
  out.map_id = in.map_id();
  out.robot_id = in.robot_id();
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  for (const proto::Detection& p : in.detections()) {
    if (p.class_id() > std::numeric_limits<uint16_t>::max()) {
      return InvalidArgument("detections of keyframe " + std::to_string(in.keyframe_id()) + ": class id " +
                             std::to_string(p.class_id()) + " does not fit 16 bits");
    }
    out.detections.push_back({static_cast<uint16_t>(p.class_id()), p.confidence(), p.bbox_cx(), p.bbox_cy(),
                              p.bbox_w(), p.bbox_h(), p.bearing_rad()});
  }
  return out;
}

void ScanToProto(const core::Scan& in, proto::Scan* out) {
  out->set_map_id(in.map_id);
  out->set_robot_id(in.robot_id);
  out->set_scan_id(in.scan_id);
  out->set_keyframe_id(in.keyframe_id);
  out->set_stamp_ns(in.stamp_ns);
  ToProto(in.pose, out->mutable_pose());
  out->set_angle_min_rad(in.angle_min_rad);
  out->set_angle_increment_rad(in.angle_increment_rad);
  out->set_range_max_m(in.range_max_m);
  out->mutable_ranges_m()->Add(in.ranges_m.begin(), in.ranges_m.end());
  out->mutable_qualities()->Add(in.qualities.begin(), in.qualities.end());
}

core::Scan ScanFromProto(const proto::Scan& in) {
  core::Scan out;
  out.map_id = in.map_id();
  out.robot_id = in.robot_id();
  out.scan_id = in.scan_id();
  out.keyframe_id = in.keyframe_id();
  out.stamp_ns = in.stamp_ns();
  out.pose = FromProto(in.pose());
  out.angle_min_rad = in.angle_min_rad();
  out.angle_increment_rad = in.angle_increment_rad();
  out.range_max_m = in.range_max_m();
  out.ranges_m.assign(in.ranges_m().begin(), in.ranges_m().end());
  out.qualities.assign(in.qualities().begin(), in.qualities().end());
  return out;
}

void LoopClosureToProto(const core::LoopClosure& in, proto::LoopClosure* out) {
  out->set_map_id(in.map_id);
  out->set_robot_id(in.robot_id);
  out->set_keyframe_id(in.keyframe_id);
  out->set_matched_robot_id(in.matched_robot_id);
  out->set_matched_keyframe_id(in.matched_keyframe_id);
  ToProto(in.relative_pose, out->mutable_relative_pose());
  out->set_score(in.score);
}

core::LoopClosure LoopClosureFromProto(const proto::LoopClosure& in) {
  core::LoopClosure out;
  out.map_id = in.map_id();
  out.robot_id = in.robot_id();
  out.keyframe_id = in.keyframe_id();
  out.matched_robot_id = in.matched_robot_id();
  out.matched_keyframe_id = in.matched_keyframe_id();
  out.relative_pose = FromProto(in.relative_pose());
  out.score = in.score();
  return out;
}

}  // namespace

void ToProto(const core::Pose& in, proto::Pose* out) {
  out->set_x(in.translation.x());
  out->set_y(in.translation.y());
  out->set_z(in.translation.z());
  out->set_qw(in.rotation.w());
  out->set_qx(in.rotation.x());
  out->set_qy(in.rotation.y());
  out->set_qz(in.rotation.z());
}

core::Pose FromProto(const proto::Pose& in) {
  core::Pose out;
  out.translation = Eigen::Vector3d(in.x(), in.y(), in.z());
  out.rotation = Eigen::Quaterniond(in.qw(), in.qx(), in.qy(), in.qz());
  return out;
}

void ToProto(const sim::SimulationEvent& in, proto::Event* out) {
  out->set_publish_ns(in.publish_ns);
  if (const auto* k = in.keyframe()) KeyframeToProto(*k, out->mutable_keyframe());
  if (const auto* d = in.detections()) DetectionsToProto(*d, out->mutable_detections());
  if (const auto* s = in.scan()) ScanToProto(*s, out->mutable_scan());
  if (const auto* l = in.loop_closure()) LoopClosureToProto(*l, out->mutable_loop_closure());
}

Result<sim::SimulationEvent> FromProto(const proto::Event& in) {
  sim::SimulationEvent out;
  out.publish_ns = in.publish_ns();
  switch (in.message_case()) {
    case proto::Event::kKeyframe: {
      Result<core::Keyframe> k = KeyframeFromProto(in.keyframe());
      if (!k.ok()) return k.status();
      out.message = std::move(k).value();
      break;
    }
    case proto::Event::kDetections: {
      Result<core::DetectionSet> d = DetectionsFromProto(in.detections());
      if (!d.ok()) return d.status();
      out.message = std::move(d).value();
      break;
    }
    case proto::Event::kScan:
      if (in.scan().ranges_m_size() != in.scan().qualities_size()) {
        return InvalidArgument("scan " + std::to_string(in.scan().scan_id()) + ": " +
                               std::to_string(in.scan().ranges_m_size()) + " ranges but " +
                               std::to_string(in.scan().qualities_size()) + " qualities");
      }
      out.message = ScanFromProto(in.scan());
      break;
    case proto::Event::kLoopClosure: out.message = LoopClosureFromProto(in.loop_closure()); break;
    default: return InvalidArgument("an event holds no message");
  }
  return out;
}

}  // namespace placegraph::sim::run_file
