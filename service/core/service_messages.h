// What the service sends on topics: acks, rejects with reasons, map events.
// Vendor-neutral mirrors of the IDL types of the same names.
#ifndef PLACEGRAPH_SERVICE_CORE_SERVICE_MESSAGES_H_
#define PLACEGRAPH_SERVICE_CORE_SERVICE_MESSAGES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace placegraph::core {

struct Ack {
  std::string map_id;
  std::string robot_id;
  uint64_t last_keyframe_id = 0;  // highest keyframe id durably committed
  uint64_t keyframes_stored = 0;
};

// Same order as the IDL's RejectReason.
enum class RejectReason : uint8_t {
  kNone = 0,
  kNonFinitePose,
  kBadQuaternion,
  kBadRobotId,
  kBadMapId,
  kUnknownMap,
  kTooManyLandmarks,
  kTooManyDetections,
  kBadClassId,
  kBadConfidence,
  kKeyframeIdRegression,
  kBadDescriptors,
  kBadScan,
  kUnknownKeyframe,
  kOverloaded,
  kPoseOutOfRange,
};
inline constexpr int kRejectReasonCount = 16;

// Stable snake_case name used by the CLI and JSON ("non_finite_pose").
std::string_view RejectReasonName(RejectReason reason);
std::optional<RejectReason> RejectReasonFromName(std::string_view name);

enum class SampleKind : uint8_t { kKeyframe = 0, kDetections, kScan, kLoopClosure };
std::string_view SampleKindName(SampleKind kind);

struct Reject {
  std::string map_id;
  std::string robot_id;
  SampleKind kind = SampleKind::kKeyframe;
  uint64_t sample_id = 0;
  RejectReason reason = RejectReason::kNone;
  std::string message;  // at most 256 characters on the wire
};

enum class EntityKind : uint8_t { kMap = 0, kPlace, kJunction, kEdge };
enum class EventKind : uint8_t { kCreated = 0, kUpdated, kMerged, kRemoved };

struct MapEvent {
  std::string map_id;
  uint64_t sequence_number = 0;
  EntityKind entity = EntityKind::kMap;
  uint64_t entity_id = 0;
  EventKind kind = EventKind::kCreated;
  uint64_t merged_into_id = 0;
  std::string detail;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_SERVICE_MESSAGES_H_
