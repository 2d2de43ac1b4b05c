// Field-level pieces of the core <-> Cyclone DDS C-type conversions: bounded strings (char
// arrays), sequences lent from or copied into std::vector, enums, poses and the reply status.
// Used only by the message conversions of this adapter.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_FIELDS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_FIELDS_H_

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "placegraph.h"
#include "service/core/pose.h"
#include "service/core/status.h"
#include "service/transport/wire_bounds.h"

namespace placegraph::transport::cyclonedds {

// Owns the arrays a converted sample points into when a core field has no layout-compatible
// buffer to lend (nested sequences, converted elements). Lives as long as the wire sample is used.
class WireBuffers {
 public:
  // A value-initialised array of `count` C structs (all zero).
  template <typename T>
  T* Allocate(size_t count) {
    static_assert(std::is_trivially_copyable_v<T>, "C wire types only");
    if (count == 0) return nullptr;
    std::shared_ptr<T[]> block(new T[count]());
    T* data = block.get();
    blocks_.push_back(std::move(block));
    return data;
  }

 private:
  std::vector<std::shared_ptr<void>> blocks_;
};

// Checks `value` against string<N - 1> (the C array holds the NUL) and copies it; `out` is
// untouched on error.
template <size_t N>
Status CopyString(std::string_view field, const std::string& value, char (&out)[N]) {
  Status status = CheckString(field, value, N - 1);
  if (status.ok()) std::memcpy(out, value.c_str(), value.size() + 1);
  return status;
}

// A received string; a peer's unterminated array is read up to its end, never beyond.
template <size_t N>
std::string FromFixed(const char (&in)[N]) {
  return std::string(in, strnlen(in, N));
}

// Points `out` at `in`'s elements without copying: the wire sample borrows from `in`, which must
// outlive the write. Cyclone serializes during dds_write and never frees a non-released buffer.
template <typename Seq, typename T>
void LendSequence(const std::vector<T>& in, Seq& out) {
  static_assert(std::is_same_v<std::remove_pointer_t<decltype(out._buffer)>, T>,
                "element types must match to lend a buffer");
  out._buffer = const_cast<T*>(in.data());
  out._length = out._maximum = static_cast<uint32_t>(in.size());
  out._release = false;
}

template <typename Seq, typename T>
void CopySequence(const Seq& in, std::vector<T>& out) {
  out.assign(in._buffer, in._buffer + in._length);
}

// Converts each element into an array owned by `buffers`, with `convert(const In&, Out&) ->
// Status`; an element's error comes back prefixed with "<field>[i]: ". Bounds are checked by the
// caller (CheckSequence) beforehand.
template <typename In, typename Seq, typename Convert>
Status ConvertToWire(std::string_view field, const std::vector<In>& in, Seq& out,
                     WireBuffers& buffers, Convert convert) {
  using Out = std::remove_pointer_t<decltype(out._buffer)>;
  out._buffer = buffers.Allocate<Out>(in.size());
  out._length = out._maximum = static_cast<uint32_t>(in.size());
  out._release = false;
  for (size_t i = 0; i < in.size(); ++i) {
    Status status = convert(in[i], out._buffer[i]);
    if (!status.ok()) {
      return Status(status.code(),
                    std::string(field) + "[" + std::to_string(i) + "]: " + status.message());
    }
  }
  return Status::Ok();
}

template <typename Seq, typename Out, typename Convert>
Status ConvertFromWire(std::string_view field, const Seq& in, std::vector<Out>& out,
                       Convert convert) {
  out.clear();
  out.resize(in._length);
  for (size_t i = 0; i < in._length; ++i) {
    Status status = convert(in._buffer[i], out[i]);
    if (!status.ok()) {
      return Status(status.code(),
                    std::string(field) + "[" + std::to_string(i) + "]: " + status.message());
    }
  }
  return Status::Ok();
}

void PoseToWire(const core::Pose& in, placegraph_msg_Pose3D& out);
core::Pose PoseFromWire(const placegraph_msg_Pose3D& in);

// Reply status: code to ReplyHeader.error, message to ReplyHeader.message, cut to the IDL's 256
// characters (a human-readable text is better cut than lost with the whole reply).
void StatusToWire(const Status& status, placegraph_msg_ReplyHeader& out);
// An error code this build does not know becomes kInternal naming the code.
Status StatusFromWire(const placegraph_msg_ReplyHeader& in);

}  // namespace placegraph::transport::cyclonedds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_CYCLONEDDS_WIRE_FIELDS_H_
