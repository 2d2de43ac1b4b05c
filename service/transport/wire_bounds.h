// The bounds of idl/placegraph.idl and the checks every vendor adapter runs before a write, so a
// sample over a bound is refused with the same message whichever DDS carries it.
#ifndef PLACEGRAPH_SERVICE_TRANSPORT_WIRE_BOUNDS_H_
#define PLACEGRAPH_SERVICE_TRANSPORT_WIRE_BOUNDS_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "service/core/status.h"

namespace placegraph::transport {

// Sequence and string bounds of idl/placegraph.idl (kept equal to it by hand).
namespace idl {
inline constexpr size_t kIdLength = 64;        // string<64>: map, robot and client ids, category
inline constexpr size_t kTextLength = 256;     // string<256>: reject messages, map event details
inline constexpr size_t kInstructionLength = 128;  // RouteStep.instruction
inline constexpr size_t kMaxLandmarks = 100000;
inline constexpr size_t kMaxDescriptorBytes = 3200000;
inline constexpr size_t kMaxDetections = 1000;
inline constexpr size_t kMaxBeams = 4096;
inline constexpr size_t kMaxRobots = 1024;
inline constexpr size_t kMaxRejectCounts = 4096;
inline constexpr size_t kMaxMaps = 1024;
inline constexpr size_t kMaxKeyframes = 4096;
inline constexpr size_t kMaxPlaces = 4096;
inline constexpr size_t kMaxPlaceObjects = 80;
inline constexpr size_t kMaxPlaceNeighbours = 64;
inline constexpr size_t kMaxPlaceRobots = 32;
inline constexpr size_t kMaxStepObjects = 64;
inline constexpr size_t kMaxSteps = 64;
inline constexpr size_t kMaxPathJunctions = 64;
inline constexpr size_t kMaxHypotheses = 32;
inline constexpr size_t kMaxRouteSteps = 1024;

// Number of values of each IDL enum (RejectReason's is core::kRejectReasonCount).
inline constexpr uint32_t kTrackingStateCount = 3;
inline constexpr uint32_t kSampleKindCount = 4;
inline constexpr uint32_t kEntityKindCount = 4;
inline constexpr uint32_t kEventKindCount = 4;
inline constexpr uint32_t kErrorCodeCount = 8;
inline constexpr uint32_t kMapQueryKindCount = 6;
inline constexpr uint32_t kJunctionTypeCount = 5;
inline constexpr uint32_t kNodeKindCount = 2;
}  // namespace idl

// kInvalidArgument "<field> has N characters, the IDL allows at most <bound>" (or a NUL byte, which
// the CDR string would silently cut at), else OK.
Status CheckString(std::string_view field, const std::string& value, size_t bound);
// kInvalidArgument "<field> has N elements, the IDL allows at most <bound>", else OK.
Status CheckSequence(std::string_view field, size_t size, size_t bound);
// Core and IDL enums list the same values in the same order, so a value maps by its index; one at
// or beyond `count` (a peer built from a newer IDL, or garbage) is kInvalidArgument.
Status CheckEnum(std::string_view field, uint32_t value, uint32_t count);

// CheckEnum, then the value cast to the other side's enum; `out` is untouched on error.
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

// ReplyHeader.message of a reply with `status`: its message cut to the IDL's 256 characters and
// at any NUL (a human-readable text is better cut than lost with the whole reply).
std::string ReplyMessageOf(const Status& status);
// The status a ReplyHeader carries (its error code and message); a code this build does not
// know becomes kInternal naming the code.
Status ReplyStatusOf(uint32_t error_code, std::string message);

// Runs each conversion step in turn and stops at the first error:
// PLACEGRAPH_WIRE_CHECK(CheckSequence(...)).
#define PLACEGRAPH_WIRE_CHECK(expr)         \
  do {                                      \
    ::placegraph::Status check_ = (expr);   \
    if (!check_.ok()) return check_;        \
  } while (false)

}  // namespace placegraph::transport

#endif  // PLACEGRAPH_SERVICE_TRANSPORT_WIRE_BOUNDS_H_
