#include "service/ingest/validation.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "service/core/utf8.h"
#include "service/mapping/place_category_filter.h"

namespace placegraph::ingest {
namespace {

Rejection Reject(core::RejectReason reason, std::string message) {
  return Rejection{reason, std::move(message)};
}

std::string HexByte(unsigned char byte) {
  char text[8];
  std::snprintf(text, sizeof(text), "0x%02x", byte);
  return text;
}

std::optional<Rejection> ValidateId(const std::string& id, const char* what,
                                    core::RejectReason reason, size_t max_length) {
  const std::string name(what);
  if (id.empty()) return Reject(reason, name + " is empty");
  if (id.size() > max_length) {
    return Reject(reason, name + " has " + std::to_string(id.size()) + " bytes, more than " +
                              std::to_string(max_length));
  }
  if (id.front() == ' ' || id.back() == ' ') {
    return Reject(reason, name + " starts or ends with a space");
  }
  std::string_view rest(id);
  while (!rest.empty()) {
    const size_t at = id.size() - rest.size();
    const core::CodePoint c = core::DecodeUtf8(rest);
    if (c.length == 0) {
      return Reject(reason, name + " is not UTF-8 at byte " + std::to_string(at) + " (" +
                                HexByte(static_cast<unsigned char>(rest.front())) + ")");
    }
    if (core::IsControlCodePoint(c.value)) {
      return Reject(reason, name + " holds control character U+" +
                                [&] {
                                  char hex[16];
                                  std::snprintf(hex, sizeof(hex), "%04X",
                                                static_cast<unsigned>(c.value));
                                  return std::string(hex);
                                }() +
                                " at byte " + std::to_string(at));
    }
    rest.remove_prefix(c.length);
  }
  return std::nullopt;
}

std::optional<Rejection> ValidateKeyframeRef(uint64_t id, const char* what) {
  if (id == 0 || id > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
    return Reject(core::RejectReason::kBadKeyframeId,
                  std::string(what) + " " + std::to_string(id) +
                      " is outside 1..9223372036854775807 (the store's signed 64-bit ids)");
  }
  return std::nullopt;
}

bool Finite(float v) { return std::isfinite(v); }

}  // namespace

Status ValidationOptions::Validate() const {
  if (max_id_length == 0 || max_id_length > 64) {
    return InvalidArgument("max_id_length must be in [1, 64] (the IDL bounds ids to 64)");
  }
  if (!(quaternion_tolerance > 0.0)) return InvalidArgument("quaternion_tolerance must be > 0");
  if (!(max_abs_position_m > 0.0 && max_abs_position_m <= 1e8)) {
    return InvalidArgument("max_abs_position_m must be in (0, 1e8] (grid cells are 32-bit)");
  }
  if (max_landmarks == 0 || max_landmarks > 100000) {
    return InvalidArgument("max_landmarks must be in [1, 100000] (the IDL bound)");
  }
  if (max_detections == 0 || max_detections > 1000) {
    return InvalidArgument("max_detections must be in [1, 1000] (the IDL bound)");
  }
  if (class_count == 0 || class_count > 0xFFFF) {
    return InvalidArgument("class_count must be in [1, 65535]");
  }
  if (max_scan_beams == 0 || max_scan_beams > 4096) {
    return InvalidArgument("max_scan_beams must be in [1, 4096] (the IDL bound)");
  }
  return Status::Ok();
}

std::optional<Rejection> ValidateIds(const std::string& map_id, const std::string& robot_id,
                                     const ValidationOptions& options) {
  if (auto r = ValidateId(robot_id, "robot id", core::RejectReason::kBadRobotId,
                          options.max_id_length)) {
    return r;
  }
  return ValidateId(map_id, "map id", core::RejectReason::kBadMapId, options.max_id_length);
}

std::optional<Rejection> ValidatePose(const core::Pose& pose, const ValidationOptions& options) {
  const auto& t = pose.translation;
  const auto& q = pose.rotation;
  const double values[] = {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
  for (double v : values) {
    if (!std::isfinite(v)) return Reject(core::RejectReason::kNonFinitePose, "pose holds NaN or infinity");
  }
  if (t.cwiseAbs().maxCoeff() > options.max_abs_position_m) {
    return Reject(core::RejectReason::kPoseOutOfRange,
                  "position coordinate beyond " + std::to_string(options.max_abs_position_m) + " m of the map origin");
  }
  const double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  if (std::abs(norm - 1.0) > options.quaternion_tolerance) {
    return Reject(core::RejectReason::kBadQuaternion,
                  "quaternion norm " + std::to_string(norm) + " is not 1 within " +
                      std::to_string(options.quaternion_tolerance));
  }
  return std::nullopt;
}

std::optional<Rejection> ValidateKeyframe(const core::Keyframe& keyframe,
                                          const ValidationOptions& options) {
  if (auto r = ValidateIds(keyframe.map_id, keyframe.robot_id, options)) return r;
  if (auto r = ValidateKeyframeRef(keyframe.keyframe_id, "keyframe id")) return r;
  if (static_cast<uint32_t>(keyframe.tracking) >= core::kTrackingStateCount) {
    return Reject(core::RejectReason::kBadTracking,
                  "tracking state " + std::to_string(static_cast<uint32_t>(keyframe.tracking)) +
                      " is not one of the " + std::to_string(core::kTrackingStateCount) +
                      " the IDL lists");
  }
  if (auto r = ValidatePose(keyframe.pose, options)) return r;
  if (keyframe.landmark_ids.size() > options.max_landmarks) {
    return Reject(core::RejectReason::kTooManyLandmarks,
                  std::to_string(keyframe.landmark_ids.size()) + " landmark ids, more than " +
                      std::to_string(options.max_landmarks));
  }
  if (!keyframe.descriptors.empty() &&
      keyframe.descriptors.size() != keyframe.landmark_ids.size() * core::kDescriptorBytes) {
    return Reject(core::RejectReason::kBadDescriptors,
                  std::to_string(keyframe.descriptors.size()) + " descriptor bytes for " +
                      std::to_string(keyframe.landmark_ids.size()) + " landmarks (expected " +
                      std::to_string(core::kDescriptorBytes) + " per landmark)");
  }
  return std::nullopt;
}

std::optional<Rejection> ValidateDetections(const core::DetectionSet& detections,
                                            const ValidationOptions& options) {
  if (auto r = ValidateIds(detections.map_id, detections.robot_id, options)) return r;
  if (auto r = ValidateKeyframeRef(detections.keyframe_id, "keyframe id")) return r;
  if (detections.detections.size() > options.max_detections) {
    return Reject(core::RejectReason::kTooManyDetections,
                  std::to_string(detections.detections.size()) + " detections, more than " +
                      std::to_string(options.max_detections));
  }
  for (size_t i = 0; i < detections.detections.size(); ++i) {
    const core::Detection& d = detections.detections[i];
    if (d.class_id >= options.class_count) {
      return Reject(core::RejectReason::kBadClassId,
                    "detection " + std::to_string(i) + " has class id " +
                        std::to_string(d.class_id) + ", outside the " +
                        std::to_string(options.class_count) + "-class list");
    }
    if (!(d.confidence >= 0.f && d.confidence <= 1.f)) {
      return Reject(core::RejectReason::kBadConfidence,
                    "detection " + std::to_string(i) + " has confidence " +
                        std::to_string(d.confidence) + ", outside [0, 1]");
    }
    if (!Finite(d.bbox_cx) || !Finite(d.bbox_cy) || !Finite(d.bbox_w) || !Finite(d.bbox_h) ||
        !Finite(d.bearing_rad)) {
      return Reject(core::RejectReason::kBadDetection,
                    "detection " + std::to_string(i) + " has a box or bearing that is NaN or infinite");
    }
    if (d.bbox_w < 0.f || d.bbox_h < 0.f) {
      return Reject(core::RejectReason::kBadDetection,
                    "detection " + std::to_string(i) + " has a negative box size");
    }
  }
  return std::nullopt;
}

std::optional<Rejection> ValidateScan(const core::Scan& scan, const ValidationOptions& options) {
  if (auto r = ValidateIds(scan.map_id, scan.robot_id, options)) return r;
  if (auto r = ValidateKeyframeRef(scan.scan_id, "scan id")) return r;
  // keyframe_id 0 says "no keyframe"; any other must be one the store can hold.
  if (scan.keyframe_id != 0) {
    if (auto r = ValidateKeyframeRef(scan.keyframe_id, "keyframe id")) return r;
  }
  if (auto r = ValidatePose(scan.pose, options)) return r;
  if (scan.ranges_m.empty() || scan.ranges_m.size() > options.max_scan_beams ||
      scan.ranges_m.size() != scan.qualities.size()) {
    return Reject(core::RejectReason::kBadScan,
                  std::to_string(scan.ranges_m.size()) + " ranges and " +
                      std::to_string(scan.qualities.size()) + " qualities (must be equal, 1 to " +
                      std::to_string(options.max_scan_beams) + ")");
  }
  if (!Finite(scan.angle_min_rad) || !Finite(scan.angle_increment_rad) ||
      !(scan.angle_increment_rad > 0.f)) {
    return Reject(core::RejectReason::kBadScan, "scan angles are not finite or the angle step is not > 0");
  }
  // The beams must not wrap past one turn: the classifier reads them as one sweep.
  if (static_cast<double>(scan.angle_increment_rad) * static_cast<double>(scan.ranges_m.size() - 1) >
      2.0 * M_PI + 1e-3) {
    return Reject(core::RejectReason::kBadScan, "scan beams span more than one turn");
  }
  if (!(scan.range_max_m > 0.f) || !Finite(scan.range_max_m)) {
    return Reject(core::RejectReason::kBadScan, "scan range_max is not finite and positive");
  }
  for (float r : scan.ranges_m) {
    // Infinity is how some drivers say "no return"; NaN is not a range.
    if (std::isnan(r) || r < 0.f) return Reject(core::RejectReason::kBadScan, "scan range is NaN or negative");
  }
  for (float q : scan.qualities) {
    if (!Finite(q)) return Reject(core::RejectReason::kBadScan, "scan quality is NaN or infinite");
  }
  return std::nullopt;
}

std::optional<Rejection> ValidateLoopClosure(const core::LoopClosure& loop_closure,
                                             const ValidationOptions& options) {
  if (auto r = ValidateIds(loop_closure.map_id, loop_closure.robot_id, options)) return r;
  if (auto r = ValidateId(loop_closure.matched_robot_id, "matched robot id",
                          core::RejectReason::kBadRobotId, options.max_id_length)) {
    return r;
  }
  if (auto r = ValidateKeyframeRef(loop_closure.keyframe_id, "keyframe id")) return r;
  if (auto r = ValidateKeyframeRef(loop_closure.matched_keyframe_id, "matched keyframe id")) return r;
  if (loop_closure.matched_robot_id == loop_closure.robot_id &&
      loop_closure.matched_keyframe_id == loop_closure.keyframe_id) {
    return Reject(core::RejectReason::kBadLoopClosure, "loop closure from a keyframe to itself");
  }
  if (auto r = ValidatePose(loop_closure.relative_pose, options)) return r;
  if (!(loop_closure.score >= 0.f && loop_closure.score <= 1.f)) {
    return Reject(core::RejectReason::kBadConfidence, "loop closure score outside [0, 1]");
  }
  return std::nullopt;
}

std::optional<Rejection> ValidateCategoryVector(const core::CategoryVector& vector, size_t categories,
                                                const ValidationOptions& options) {
  if (auto r = ValidateIds(vector.map_id, vector.robot_id, options)) return r;
  if (auto r = ValidateKeyframeRef(vector.keyframe_id, "keyframe id")) return r;
  const std::vector<double> probabilities(vector.probabilities.begin(), vector.probabilities.end());
  if (Status s = mapping::CheckCategoryVector(probabilities, categories); !s.ok()) {
    return Reject(core::RejectReason::kBadCategoryVector, s.message());
  }
  return std::nullopt;
}

}  // namespace placegraph::ingest
