// Field-level pieces of the core <-> Fast DDS wire conversions: bounded strings and sequences,
// enums, poses and the reply status. Used only by the message conversions of this adapter.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fastrtps/utils/fixed_size_string.hpp>

#include "placegraph.h"
#include "service/core/pose.h"
#include "service/core/status.h"

namespace placegraph::transport::fastdds {

// kInvalidArgument "<field> has N characters, the IDL allows at most <bound>" (or a NUL byte, which
// the CDR string would silently cut at), else OK.
Status CheckString(std::string_view field, const std::string& value, size_t bound);
// kInvalidArgument "<field> has N elements, the IDL allows at most <bound>", else OK.
Status CheckSequence(std::string_view field, size_t size, size_t bound);

// Checks `value` against string<N> and copies it; `out` is untouched on error.
template <size_t N>
Status CopyString(std::string_view field, const std::string& value,
                  eprosima::fastrtps::fixed_string<N>& out) {
  Status status = CheckString(field, value, N);
  if (status.ok()) out = value;
  return status;
}

template <size_t N>
std::string FromFixed(const eprosima::fastrtps::fixed_string<N>& value) {
  return std::string(value.c_str(), value.size());
}

// Enums: core and IDL enums list the same values in the same order (kept so by hand), so a value
// maps by its index. `count` is the number of values; anything at or beyond it is refused, which
// covers a peer built from a newer IDL and garbage alike.
Status CheckEnum(std::string_view field, uint32_t value, uint32_t count);

// Number of values of each IDL enum (RejectReason's is core::kRejectReasonCount).
inline constexpr uint32_t kTrackingStateCount = 3;
inline constexpr uint32_t kSampleKindCount = 4;
inline constexpr uint32_t kEntityKindCount = 4;
inline constexpr uint32_t kEventKindCount = 4;
inline constexpr uint32_t kErrorCodeCount = 8;
inline constexpr uint32_t kMapQueryKindCount = 6;
inline constexpr uint32_t kJunctionTypeCount = 5;
inline constexpr uint32_t kNodeKindCount = 2;

template <typename WireEnum, typename CoreEnum>
Status EnumToWire(std::string_view field, CoreEnum value, uint32_t count, WireEnum& out) {
  Status status = CheckEnum(field, static_cast<uint32_t>(value), count);
  if (status.ok()) out = static_cast<WireEnum>(value);
  return status;
}

template <typename CoreEnum, typename WireEnum>
Status EnumFromWire(std::string_view field, WireEnum value, uint32_t count, CoreEnum& out) {
  Status status = CheckEnum(field, static_cast<uint32_t>(value), count);
  if (status.ok()) out = static_cast<CoreEnum>(value);
  return status;
}

void PoseToWire(const core::Pose& in, msg::Pose3D& out);
core::Pose PoseFromWire(const msg::Pose3D& in);

// Reply status: code to ReplyHeader.error, message to ReplyHeader.message, cut to the IDL's 256
// characters (a human-readable text is better cut than lost with the whole reply).
void StatusToWire(const Status& status, msg::ReplyHeader& out);
// An error code this build does not know becomes kInternal naming the code.
Status StatusFromWire(const msg::ReplyHeader& in);

// Converts each element with `convert(const In&, Out&) -> Status`; an element's error comes back
// prefixed with "<field>[i]: ". Bounds are checked by the caller (CheckSequence) beforehand.
template <typename In, typename Out, typename Convert>
Status ConvertSequence(std::string_view field, const std::vector<In>& in, std::vector<Out>& out,
                       Convert convert) {
  out.clear();
  out.resize(in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    Status status = convert(in[i], out[i]);
    if (!status.ok()) {
      return Status(status.code(),
                    std::string(field) + "[" + std::to_string(i) + "]: " + status.message());
    }
  }
  return Status::Ok();
}

// Runs each conversion step in turn and stops at the first error:
// PLACEGRAPH_WIRE_TRY(CopyString(...)).
#define PLACEGRAPH_WIRE_TRY(expr)          \
  do {                                     \
    ::placegraph::Status status_ = (expr); \
    if (!status_.ok()) return status_;     \
  } while (false)

}  // namespace placegraph::transport::fastdds

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_FASTDDS_WIRE_FIELDS_H_
