// Field-copy pieces of the Cyclone DDS conversions: bounded strings (char arrays), enums,
// sequences lent from or copied into std::vector, poses. Included by the conversion files only.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_FIELDS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_FIELDS_H_

#include <algorithm>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "service/transport/cyclonedds/conversions.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::transport::cyclonedds::wire {

// Copies `value` into a string<N - 1> (the C array holds the NUL). DdsTransport checked the
// bound; a longer value is cut rather than allowed to overrun the array.
template <size_t N>
void CopyString(const std::string& value, char (&out)[N]) {
  const size_t size = std::min(value.size(), N - 1);
  std::memcpy(out, value.data(), size);
  out[size] = '\0';
}

// A received string up to its first NUL (an unterminated array up to its end, never beyond). For
// strings Cyclone placed in buffers it allocated (sequence elements): their bytes after the NUL
// are whatever the memory held.
template <size_t N>
std::string Text(const char (&in)[N]) {
  return std::string(in, strnlen(in, N));
}

// A top-level string field of a sample ReaderThread took into its zeroed buffer: up to its last
// non-NUL byte, so a NUL inside an id stays visible and ingest refuses the id instead of storing
// what comes before the NUL.
template <size_t N>
std::string SampleText(const char (&in)[N]) {
  size_t size = N;
  while (size > 0 && in[size - 1] == '\0') --size;
  return std::string(in, size);
}

template <typename CoreEnum, typename WireEnum>
CoreEnum Enum(WireEnum value) {
  return EnumFromWire<CoreEnum>(static_cast<uint32_t>(value));
}

template <typename WireEnum, typename CoreEnum>
WireEnum ToEnum(CoreEnum value) {
  return static_cast<WireEnum>(value);
}

// Points `out` at `in`'s elements without copying: the wire sample borrows from `in`, which must
// outlive the write. Cyclone serializes during dds_write and never frees a non-released buffer.
template <typename Seq, typename T>
void Lend(const std::vector<T>& in, Seq& out) {
  static_assert(std::is_same_v<std::remove_pointer_t<decltype(out._buffer)>, T>,
                "element types must match to lend a buffer");
  out._buffer = const_cast<T*>(in.data());
  out._length = out._maximum = static_cast<uint32_t>(in.size());
  out._release = false;
}

template <typename Seq, typename T>
void Copy(const Seq& in, std::vector<T>& out) {
  out.assign(in._buffer, in._buffer + in._length);
}

// Copies each element into an array owned by `buffers` with `copy(const In&, Out&)`.
template <typename In, typename Seq, typename CopyElement>
void ToWireEach(const std::vector<In>& in, Seq& out, WireBuffers& buffers, CopyElement copy) {
  using Out = std::remove_pointer_t<decltype(out._buffer)>;
  out._buffer = buffers.Allocate<Out>(in.size());
  out._length = out._maximum = static_cast<uint32_t>(in.size());
  out._release = false;
  for (size_t i = 0; i < in.size(); ++i) copy(in[i], out._buffer[i]);
}

template <typename Seq, typename Out, typename CopyElement>
void FromWireEach(const Seq& in, std::vector<Out>& out, CopyElement copy) {
  out.clear();
  out.resize(in._length);
  for (size_t i = 0; i < in._length; ++i) copy(in._buffer[i], out[i]);
}

inline void ToWire(const core::Pose& in, placegraph_msg_Pose3D& out) {
  out = {in.translation.x(), in.translation.y(), in.translation.z(), in.rotation.w(),
         in.rotation.x(),    in.rotation.y(),    in.rotation.z()};
}

inline core::Pose FromWire(const placegraph_msg_Pose3D& in) {
  core::Pose pose;
  pose.translation = Eigen::Vector3d(in.x, in.y, in.z);
  pose.rotation = Eigen::Quaterniond(in.qw, in.qx, in.qy, in.qz);
  return pose;
}

}  // namespace placegraph::transport::cyclonedds::wire

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_FIELDS_H_
