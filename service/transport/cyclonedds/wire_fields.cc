#include "service/transport/cyclonedds/wire_fields.h"

namespace placegraph::transport::cyclonedds {

void PoseToWire(const core::Pose& in, placegraph_msg_Pose3D& out) {
  out.x = in.translation.x();
  out.y = in.translation.y();
  out.z = in.translation.z();
  out.qw = in.rotation.w();
  out.qx = in.rotation.x();
  out.qy = in.rotation.y();
  out.qz = in.rotation.z();
}

core::Pose PoseFromWire(const placegraph_msg_Pose3D& in) {
  core::Pose pose;
  pose.translation = Eigen::Vector3d(in.x, in.y, in.z);
  pose.rotation = Eigen::Quaterniond(in.qw, in.qx, in.qy, in.qz);
  return pose;
}

void StatusToWire(const Status& status, placegraph_msg_ReplyHeader& out) {
  // The core and wire error codes are the same list (status.h says so).
  out.error = static_cast<placegraph_msg_ErrorCode>(status.code());
  const std::string message = ReplyMessageOf(status);
  std::memcpy(out.message, message.c_str(), message.size() + 1);
}

Status StatusFromWire(const placegraph_msg_ReplyHeader& in) {
  return ReplyStatusOf(static_cast<uint32_t>(in.error), FromFixed(in.message));
}

}  // namespace placegraph::transport::cyclonedds
