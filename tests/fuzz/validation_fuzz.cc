// placegraph-fuzz-validation: structure-aware. The input is read as one keyframe, detection set,
// scan, loop closure, edge state report or category vector (FuzzedDataProvider), which the ingest
// validation must accept exactly when it obeys README's rules (accepted_sample.h).
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "tests/fuzz/accepted_sample.h"

namespace placegraph::fuzz {
namespace {

// Values near the rules' edges are far likelier than a uniform double: pick a kind first.
double Real(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 4)) {
    case 0: {
      static constexpr double kEdges[] = {0.0, -0.0, 1.0, -1.0, 1e6, -1e6, 1e6 + 1e-6, 2 * M_PI,
                                          std::numeric_limits<double>::quiet_NaN(),
                                          std::numeric_limits<double>::infinity(),
                                          -std::numeric_limits<double>::infinity(),
                                          std::numeric_limits<double>::denorm_min(),
                                          std::numeric_limits<double>::max(),
                                          std::numeric_limits<float>::max()};
      return kEdges[in.ConsumeIntegralInRange<size_t>(0, std::size(kEdges) - 1)];
    }
    case 1: return in.ConsumeFloatingPointInRange(-2.0, 2.0);
    case 2: return in.ConsumeProbability<double>();
    case 3: return in.ConsumeFloatingPoint<double>();
    default: return in.ConsumeIntegral<int16_t>();
  }
}

float Real32(FuzzedDataProvider& in) { return static_cast<float>(Real(in)); }

std::string Id(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0: return "robot-1";
    case 1: return std::string(in.ConsumeIntegralInRange<size_t>(63, 66), 'r');
    default: return in.ConsumeRandomLengthString(80);
  }
}

uint64_t SampleId(FuzzedDataProvider& in) {
  if (in.ConsumeBool()) return in.ConsumeIntegralInRange<uint64_t>(0, 3);
  return in.ConsumeIntegral<uint64_t>();
}

core::Pose Pose(FuzzedDataProvider& in) {
  core::Pose pose;
  pose.translation = {Real(in), Real(in), Real(in)};
  if (in.ConsumeBool()) {
    pose.rotation = Eigen::Quaterniond(Real(in), Real(in), Real(in), Real(in));
  } else {
    pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(Real(in), Eigen::Vector3d::UnitZ()));
  }
  return pose;
}

// Mostly small (fast; 0 when the input has run out), one in `odds / 2` at the bound or one past.
size_t Count(FuzzedDataProvider& in, size_t bound, size_t odds = 32) {
  const size_t pick = in.ConsumeIntegralInRange<size_t>(0, odds - 1);
  if (pick == odds - 2) return bound;
  if (pick == odds - 1) return bound + 1;
  return pick % 30;
}

core::Keyframe Keyframe(FuzzedDataProvider& in) {
  core::Keyframe k;
  k.map_id = Id(in);
  k.robot_id = Id(in);
  k.keyframe_id = SampleId(in);
  k.stamp_ns = in.ConsumeIntegral<int64_t>();
  k.pose = Pose(in);
  k.tracking = static_cast<core::TrackingState>(in.ConsumeIntegralInRange<uint8_t>(0, 4));
  // 800 KB of ids at the bound: rarer, else zeroing them took about 30 % of the target's time (perf).
  k.landmark_ids.resize(Count(in, 100000, 512));
  for (size_t i = 0; i < k.landmark_ids.size() && in.remaining_bytes() > 0; ++i) {
    k.landmark_ids[i] = in.ConsumeIntegral<uint64_t>();
  }
  // Descriptors only for a few landmarks: the rule is the same at any count, and 3.2 MB of them
  // at the landmark bound cost more than the rest of the input.
  if (k.landmark_ids.size() < 32 && in.ConsumeBool()) {
    size_t bytes = 32 * k.landmark_ids.size();
    const int off_by = in.ConsumeIntegralInRange(-1, 1);  // one byte short or over, or exact
    if (off_by < 0 && bytes > 0) --bytes;
    if (off_by > 0) ++bytes;
    k.descriptors.resize(bytes);
  }
  return k;
}

core::DetectionSet Detections(FuzzedDataProvider& in) {
  core::DetectionSet s;
  s.map_id = Id(in);
  s.robot_id = Id(in);
  s.keyframe_id = SampleId(in);
  s.detections.resize(Count(in, 1000));
  for (core::Detection& d : s.detections) {
    if (in.remaining_bytes() == 0) break;
    d.class_id = in.ConsumeBool() ? in.ConsumeIntegralInRange<uint16_t>(0, 81) : in.ConsumeIntegral<uint16_t>();
    d.confidence = Real32(in);
    d.bbox_cx = Real32(in);
    d.bbox_cy = Real32(in);
    d.bbox_w = Real32(in);
    d.bbox_h = Real32(in);
    d.bearing_rad = Real32(in);
  }
  return s;
}

core::Scan Scan(FuzzedDataProvider& in) {
  core::Scan s;
  s.map_id = Id(in);
  s.robot_id = Id(in);
  s.scan_id = SampleId(in);
  s.keyframe_id = SampleId(in);
  s.pose = Pose(in);
  s.angle_min_rad = Real32(in);
  s.angle_increment_rad = in.ConsumeBool() ? Real32(in) : static_cast<float>(2 * M_PI / 360);
  s.range_max_m = Real32(in);
  const size_t beams = Count(in, 4096);
  s.ranges_m.resize(beams);
  s.qualities.resize(in.ConsumeBool() ? beams : Count(in, 4096));
  for (float& r : s.ranges_m) {
    if (in.remaining_bytes() == 0) break;
    r = Real32(in);
  }
  for (float& q : s.qualities) {
    if (in.remaining_bytes() == 0) break;
    q = Real32(in);
  }
  return s;
}

core::LoopClosure LoopClosure(FuzzedDataProvider& in) {
  core::LoopClosure c;
  c.map_id = Id(in);
  c.robot_id = Id(in);
  c.keyframe_id = SampleId(in);
  c.matched_robot_id = in.ConsumeBool() ? c.robot_id : Id(in);
  c.matched_keyframe_id = in.ConsumeBool() ? c.keyframe_id : SampleId(in);
  c.relative_pose = Pose(in);
  c.score = Real32(in);
  return c;
}

core::EdgeStateReport EdgeState(FuzzedDataProvider& in) {
  core::EdgeStateReport r;
  r.map_id = Id(in);
  r.robot_id = Id(in);
  r.edge_id = SampleId(in);
  r.blocked = in.ConsumeBool();
  // At the 256-byte bound, one past it, or any text (control characters, malformed UTF-8).
  if (in.ConsumeBool()) {
    r.reason.assign(in.ConsumeIntegralInRange<size_t>(255, 257), 'x');
  } else {
    r.reason = in.ConsumeRandomLengthString(300);
  }
  r.stamp_ns = in.ConsumeIntegral<int64_t>();
  return r;
}

core::CategoryVector CategoryVector(FuzzedDataProvider& in) {
  core::CategoryVector v;
  v.map_id = Id(in);
  v.robot_id = Id(in);
  v.keyframe_id = SampleId(in);
  v.stamp_ns = in.ConsumeIntegral<int64_t>();
  // The default list's 8 entries or near it, or up to the IDL bound and one past it.
  const size_t count = in.ConsumeBool() ? in.ConsumeIntegralInRange<size_t>(7, 9) : Count(in, 64);
  double sum = 0.0;
  for (size_t i = 0; i < count && in.remaining_bytes() > 0; ++i) {
    v.probabilities.push_back(Real32(in));
    sum += v.probabilities.back();
  }
  // Normalised, a vector sums to 1 within rounding (else the sum rule refuses nearly every one).
  if (in.ConsumeBool() && std::isfinite(sum) && sum > 0.0) {
    for (float& p : v.probabilities) p = static_cast<float>(p / sum);
  }
  return v;
}

}  // namespace
}  // namespace placegraph::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace placegraph::fuzz;
  FuzzedDataProvider in(data, size);
  switch (in.ConsumeIntegralInRange(0, 5)) {
    case 0: CheckReceivedSample(Keyframe(in)); break;
    case 1: CheckReceivedSample(Detections(in)); break;
    case 2: CheckReceivedSample(Scan(in)); break;
    case 3: CheckReceivedSample(LoopClosure(in)); break;
    case 4: CheckReceivedSample(EdgeState(in)); break;
    default: CheckReceivedSample(CategoryVector(in)); break;
  }
  return 0;
}
