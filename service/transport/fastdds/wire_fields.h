// Field-copy pieces of the Fast DDS conversions: bounded strings, enums, poses, sequences of
// nested types. Included by the conversion files only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_

#include <string>
#include <vector>

#include "service/transport/fastdds/conversions.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::transport::fastdds::wire {

template <size_t N>
std::string Text(const eprosima::fastrtps::fixed_string<N>& value) {
  return std::string(value.c_str(), value.size());
}

template <typename CoreEnum, typename WireEnum>
CoreEnum Enum(WireEnum value) {
  return EnumFromWire<CoreEnum>(static_cast<uint32_t>(value));
}

inline void ToWire(const core::Pose& in, msg::Pose3D& out) {
  out.x(in.translation.x());
  out.y(in.translation.y());
  out.z(in.translation.z());
  out.qw(in.rotation.w());
  out.qx(in.rotation.x());
  out.qy(in.rotation.y());
  out.qz(in.rotation.z());
}

inline core::Pose FromWire(const msg::Pose3D& in) {
  core::Pose pose;
  pose.translation = Eigen::Vector3d(in.x(), in.y(), in.z());
  pose.rotation = Eigen::Quaterniond(in.qw(), in.qx(), in.qy(), in.qz());
  return pose;
}

// Element-wise copies of the nested types.
template <typename In, typename Out, typename Copy>
void CopyEach(const std::vector<In>& in, std::vector<Out>& out, Copy copy) {
  out.clear();
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) copy(in[i], out[i]);
}

}  // namespace placegraph::transport::fastdds::wire

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_
