#include "service/core/service_messages.h"

#include <array>

namespace placegraph::core {
namespace {

constexpr std::array<std::string_view, kRejectReasonCount> kRejectNames = {
    "none",           "non_finite_pose",      "bad_quaternion",    "bad_robot_id",
    "bad_map_id",     "unknown_map",          "too_many_landmarks", "too_many_detections",
    "bad_class_id",   "bad_confidence",       "keyframe_id_regression", "bad_descriptors",
    "bad_scan",       "unknown_keyframe",     "overloaded",        "pose_out_of_range",
    "bad_keyframe_id", "bad_tracking",        "bad_detection",     "bad_loop_closure",
    "duplicate_detections", "undecodable", "unknown_edge", "bad_value", "bad_category_vector",
    "robot_identity_mismatch",
};

}  // namespace

std::string_view RejectReasonName(RejectReason reason) {
  const auto i = static_cast<size_t>(reason);
  return i < kRejectNames.size() ? kRejectNames[i] : "unknown";
}

std::optional<RejectReason> RejectReasonFromName(std::string_view name) {
  for (size_t i = 0; i < kRejectNames.size(); ++i) {
    if (kRejectNames[i] == name) return static_cast<RejectReason>(i);
  }
  return std::nullopt;
}

std::string_view SampleKindName(SampleKind kind) {
  switch (kind) {
    case SampleKind::kKeyframe: return "keyframe";
    case SampleKind::kDetections: return "detections";
    case SampleKind::kScan: return "scan";
    case SampleKind::kLoopClosure: return "loop_closure";
    case SampleKind::kEdgeState: return "edge_state";
    case SampleKind::kCategoryVector: return "category_vector";
  }
  return "unknown";
}

}  // namespace placegraph::core
