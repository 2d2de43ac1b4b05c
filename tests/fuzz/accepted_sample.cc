#include "tests/fuzz/accepted_sample.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "service/core/map_categories.h"
#include "service/ingest/edge_state_validation.h"
#include "service/ingest/validation.h"
#include "service/transport/wire_bounds.h"
#include "tests/fuzz/fuzz_expect.h"

namespace placegraph::fuzz {
namespace {

constexpr uint64_t kMaxStoredId = 9223372036854775807ull;  // the store's signed 64-bit ids

// README "Ids" control and formatting characters.
bool ControlOrFormatting(uint32_t c) {
  return c < 0x20 || c == 0x7F || (c >= 0x80 && c <= 0x9F) || c == 0x2028 || c == 0x2029 ||
         c == 0x200E || c == 0x200F || (c >= 0x202A && c <= 0x202E) ||
         (c >= 0x2066 && c <= 0x2069) || c == 0xFEFF;
}

// RFC 3629 by its table of well-formed byte sequences, written apart from service/core/utf8, and
// no control or formatting character.
bool PrintableText(const std::string& id) {
  size_t i = 0;
  while (i < id.size()) {
    const auto byte = [&](size_t k) { return static_cast<unsigned char>(id[k]); };
    const unsigned char b0 = byte(i);
    size_t length = 0;
    unsigned char low = 0x80, high = 0xBF;  // the second byte's range
    if (b0 < 0x80) length = 1;
    else if (b0 >= 0xC2 && b0 <= 0xDF) length = 2;
    else if (b0 == 0xE0) length = 3, low = 0xA0;
    else if ((b0 >= 0xE1 && b0 <= 0xEC) || b0 == 0xEE || b0 == 0xEF) length = 3;
    else if (b0 == 0xED) length = 3, high = 0x9F;
    else if (b0 == 0xF0) length = 4, low = 0x90;
    else if (b0 >= 0xF1 && b0 <= 0xF3) length = 4;
    else if (b0 == 0xF4) length = 4, high = 0x8F;
    else return false;
    if (i + length > id.size()) return false;
    uint32_t c = length == 1 ? b0 : length == 2 ? (b0 & 0x1F) : length == 3 ? (b0 & 0x0F) : (b0 & 0x07);
    for (size_t k = 1; k < length; ++k) {
      const unsigned char b = byte(i + k);
      if (k == 1 ? (b < low || b > high) : (b < 0x80 || b > 0xBF)) return false;
      c = c << 6 | (b & 0x3F);
    }
    if (ControlOrFormatting(c)) return false;
    i += length;
  }
  return true;
}

bool WellFormedId(const std::string& id) {
  return !id.empty() && id.size() <= 64 && id.front() != ' ' && id.back() != ' ' && PrintableText(id);
}

bool StoredId(uint64_t id) { return id >= 1 && id <= kMaxStoredId; }

bool GoodPose(const core::Pose& pose) {
  const auto& t = pose.translation;
  const auto& q = pose.rotation;
  for (double v : {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()}) {
    if (!std::isfinite(v)) return false;
  }
  for (double v : {t.x(), t.y(), t.z()}) {
    if (std::abs(v) > 1e6) return false;
  }
  const double norm = std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  return std::abs(norm - 1.0) <= 1e-3;
}

// `obeys`: the restated rules for `sample` (ObeysRules, or with its map's category count).
template <typename Core, typename Obeys>
void CheckVerdict(const Core& sample, const std::optional<ingest::Rejection>& rejection, Obeys obeys) {
  if (rejection) {
    Expect(!obeys(sample), "validation refuses only a sample that breaks a rule");
    Expect(rejection->reason != core::RejectReason::kNone, "a refusal names its reason");
    Expect(!rejection->message.empty(), "a refusal says why");
  } else {
    Expect(obeys(sample), "validation accepts only a sample that obeys every rule");
  }
}

}  // namespace

bool ObeysRules(const core::Keyframe& k) {
  if (!WellFormedId(k.map_id) || !WellFormedId(k.robot_id) || !StoredId(k.keyframe_id)) return false;
  if (static_cast<uint32_t>(k.tracking) >= 3 || !GoodPose(k.pose)) return false;
  if (k.landmark_ids.size() > 100000) return false;
  return k.descriptors.empty() || k.descriptors.size() == 32 * k.landmark_ids.size();
}

bool ObeysRules(const core::DetectionSet& s) {
  if (!WellFormedId(s.map_id) || !WellFormedId(s.robot_id) || !StoredId(s.keyframe_id)) return false;
  if (s.detections.size() > 1000) return false;
  for (const core::Detection& d : s.detections) {
    if (d.class_id >= 80 || !(d.confidence >= 0.f && d.confidence <= 1.f)) return false;
    for (float v : {d.bbox_cx, d.bbox_cy, d.bbox_w, d.bbox_h, d.bearing_rad}) {
      if (!std::isfinite(v)) return false;
    }
    if (d.bbox_w < 0.f || d.bbox_h < 0.f) return false;
  }
  return true;
}

bool ObeysRules(const core::Scan& s) {
  if (!WellFormedId(s.map_id) || !WellFormedId(s.robot_id) || !StoredId(s.scan_id)) return false;
  if (s.keyframe_id != 0 && !StoredId(s.keyframe_id)) return false;
  if (!GoodPose(s.pose)) return false;
  const size_t beams = s.ranges_m.size();
  if (beams == 0 || beams > 4096 || s.qualities.size() != beams) return false;
  if (!std::isfinite(s.angle_min_rad) || !std::isfinite(s.angle_increment_rad) ||
      !(s.angle_increment_rad > 0.f)) {
    return false;
  }
  if (double(s.angle_increment_rad) * double(beams - 1) > 2.0 * M_PI + 1e-3) return false;
  if (!std::isfinite(s.range_max_m) || !(s.range_max_m > 0.f)) return false;
  for (float r : s.ranges_m) {
    if (std::isnan(r) || r < 0.f) return false;
  }
  for (float q : s.qualities) {
    if (!std::isfinite(q)) return false;
  }
  return true;
}

bool ObeysRules(const core::LoopClosure& c) {
  if (!WellFormedId(c.map_id) || !WellFormedId(c.robot_id) || !WellFormedId(c.matched_robot_id)) return false;
  if (!StoredId(c.keyframe_id) || !StoredId(c.matched_keyframe_id)) return false;
  if (c.robot_id == c.matched_robot_id && c.keyframe_id == c.matched_keyframe_id) return false;
  return GoodPose(c.relative_pose) && c.score >= 0.f && c.score <= 1.f;
}

bool ObeysRules(const core::EdgeStateReport& r) {
  return WellFormedId(r.map_id) && WellFormedId(r.robot_id) && r.reason.size() <= 256 && PrintableText(r.reason);
}

bool ObeysRules(const core::CategoryVector& v, size_t categories) {
  if (!WellFormedId(v.map_id) || !WellFormedId(v.robot_id) || !StoredId(v.keyframe_id)) return false;
  if (v.probabilities.size() != categories) return false;
  double sum = 0.0;
  for (float p : v.probabilities) {
    if (!std::isfinite(p) || p < 0.f) return false;
    sum += p;
  }
  return std::abs(sum - 1.0) <= 1e-3;
}

void CheckReceivedSample(const transport::WireMessage& message) {
  const ingest::ValidationOptions options;
  const auto rules = [](const auto& sample) { return ObeysRules(sample); };
  std::visit(
      [&](const auto& sample) {
        using Core = std::decay_t<decltype(sample)>;
        if (!transport::CheckWireEnums(sample).ok()) return;  // refused as undecodable
        if constexpr (std::is_same_v<Core, core::Keyframe>) {
          CheckVerdict(sample, ingest::ValidateKeyframe(sample, options), rules);
        } else if constexpr (std::is_same_v<Core, core::DetectionSet>) {
          CheckVerdict(sample, ingest::ValidateDetections(sample, options), rules);
        } else if constexpr (std::is_same_v<Core, core::Scan>) {
          CheckVerdict(sample, ingest::ValidateScan(sample, options), rules);
        } else if constexpr (std::is_same_v<Core, core::LoopClosure>) {
          CheckVerdict(sample, ingest::ValidateLoopClosure(sample, options), rules);
        } else if constexpr (std::is_same_v<Core, core::EdgeStateReport>) {
          CheckVerdict(sample, ingest::ValidateEdgeStateReport(sample, options), rules);
        } else if constexpr (std::is_same_v<Core, core::CategoryVector>) {
          static const size_t kDefaultCategories = core::DefaultPlaceCategories().size();
          for (size_t categories : {kDefaultCategories, std::max<size_t>(sample.probabilities.size(), 1)}) {
            CheckVerdict(sample, ingest::ValidateCategoryVector(sample, categories, options),
                         [&](const Core& v) { return ObeysRules(v, categories); });
          }
        }
      },
      message);
}

}  // namespace placegraph::fuzz
