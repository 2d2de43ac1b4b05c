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
  kBadKeyframeId,        // 0, or beyond the store's signed 64-bit integer
  kBadTracking,          // tracking state outside the IDL's TrackingState
  kBadDetection,         // bounding box or bearing not finite, or a negative size
  kBadLoopClosure,       // a loop closure to its own keyframe
  kDuplicateDetections,  // a second, different detection set for one keyframe
  kUndecodable,          // the sample could not be decoded (sender known from its writer)
  kUnknownEdge,          // an edge state report naming an edge the map does not hold
  kBadValue,             // a field outside its rules (an edge state report's reason)
  kBadCategoryVector,    // not one finite, non-negative entry per map category summing to 1
  kRobotIdentityMismatch,  // DDS Security: the writer is authenticated as another robot
};
inline constexpr int kRejectReasonCount = 26;

// Stable snake_case name used by the CLI and JSON ("non_finite_pose").
std::string_view RejectReasonName(RejectReason reason);
std::optional<RejectReason> RejectReasonFromName(std::string_view name);

enum class SampleKind : uint8_t { kKeyframe = 0, kDetections, kScan, kLoopClosure, kEdgeState, kCategoryVector };
std::string_view SampleKindName(SampleKind kind);

struct Reject {
  std::string map_id;
  std::string robot_id;
  SampleKind kind = SampleKind::kKeyframe;
  uint64_t sample_id = 0;
  RejectReason reason = RejectReason::kNone;
  std::string message;  // at most 256 characters on the wire
};

// A sample a transport received and could not decode (malformed CDR, a string over its bound or
// without its closing NUL, an enum value the vendor refuses), with what is known of its sender:
// the ids its writer's last decodable sample carried (empty when it sent none).
struct UndecodableSample {
  SampleKind kind = SampleKind::kKeyframe;  // the topic it came on
  std::string writer;    // the DDS writer's GUID, 32 hex digits
  std::string map_id;
  std::string robot_id;
  std::string what;      // why, as far as the vendor tells
};

// With DDS Security: a sample whose robot_id is not the robot its writer authenticated as (the
// writer's partition, which the robot's permissions tie to its certificate's CN).
struct IdentityMismatch {
  SampleKind kind = SampleKind::kKeyframe;
  std::string writer;    // the DDS writer's GUID, 32 hex digits
  std::string map_id;
  std::string robot_id;  // as the sample claims
  uint64_t sample_id = 0;
  std::string identity;  // the writer's partitions, comma-separated ("" when it announced none)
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
