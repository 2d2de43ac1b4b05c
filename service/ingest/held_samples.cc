#include "service/ingest/held_samples.h"

#include <utility>

namespace placegraph::ingest {
namespace {

// What a held sample costs in memory, near enough to bound it.
size_t BytesOf(const HeldSample& sample) {
  size_t bytes = sizeof(HeldSample) + 4 * 64;  // the sample, its ids, the map node
  if (const auto* d = std::get_if<core::DetectionSet>(&sample.payload)) {
    bytes += d->detections.size() * sizeof(core::Detection);
  } else if (const auto* s = std::get_if<core::Scan>(&sample.payload)) {
    bytes += (s->ranges_m.size() + s->qualities.size()) * sizeof(float);
  }
  return bytes;
}

}  // namespace

const std::string& SenderOf(const HeldSample& sample) {
  return std::visit([](const auto& payload) -> const std::string& { return payload.robot_id; },
                    sample.payload);
}

bool HeldSamples::Hold(HeldSample sample) {
  const size_t bytes = BytesOf(sample);
  const std::pair<std::string, std::string> sender{sample.map_id, SenderOf(sample)};
  Usage& robot = per_robot_[sender];
  if (total_.samples + 1 > bounds_.samples || total_.bytes + bytes > bounds_.bytes ||
      robot.samples + 1 > bounds_.samples_per_robot || robot.bytes + bytes > bounds_.bytes_per_robot) {
    if (robot.samples == 0) per_robot_.erase(sender);
    return false;
  }
  robot.samples += 1;
  robot.bytes += bytes;
  total_.samples += 1;
  total_.bytes += bytes;
  Key key{sample.map_id, sample.robot_id, sample.keyframe_id};
  samples_.emplace(std::move(key), std::move(sample));
  return true;
}

const core::DetectionSet* HeldSamples::FindDetections(const std::string& map_id,
                                                      const std::string& robot_id,
                                                      uint64_t keyframe_id) const {
  auto [first, last] = samples_.equal_range({map_id, robot_id, keyframe_id});
  for (auto it = first; it != last; ++it) {
    if (const auto* d = std::get_if<core::DetectionSet>(&it->second.payload)) return d;
  }
  return nullptr;
}

void HeldSamples::Forget(const HeldSample& sample) {
  const size_t bytes = BytesOf(sample);
  total_.samples -= 1;
  total_.bytes -= bytes;
  auto it = per_robot_.find({sample.map_id, SenderOf(sample)});
  if (it == per_robot_.end()) return;
  it->second.samples -= 1;
  it->second.bytes -= bytes;
  if (it->second.samples == 0) per_robot_.erase(it);
}

std::vector<HeldSample> HeldSamples::TakeUpTo(const std::string& map_id,
                                              const std::string& robot_id, uint64_t keyframe_id) {
  std::vector<HeldSample> taken;
  auto it = samples_.lower_bound({map_id, robot_id, 0});
  while (it != samples_.end() && std::get<0>(it->first) == map_id &&
         std::get<1>(it->first) == robot_id && std::get<2>(it->first) <= keyframe_id) {
    Forget(it->second);
    taken.push_back(std::move(it->second));
    it = samples_.erase(it);
  }
  return taken;
}

std::vector<HeldSample> HeldSamples::TakeHeldBefore(
    int64_t held_before_ns, const std::function<bool(const std::string&, const std::string&)>& stale) {
  std::vector<HeldSample> taken;
  for (auto it = samples_.begin(); it != samples_.end();) {
    if (it->second.held_since_ns < held_before_ns && stale(it->second.map_id, it->second.robot_id)) {
      Forget(it->second);
      taken.push_back(std::move(it->second));
      it = samples_.erase(it);
    } else {
      ++it;
    }
  }
  return taken;
}

uint64_t DigestOf(const std::vector<core::Detection>& detections) {
  uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](const void* data, size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  };
  for (const core::Detection& d : detections) {
    mix(&d.class_id, sizeof d.class_id);
    for (float f : {d.confidence, d.bbox_cx, d.bbox_cy, d.bbox_w, d.bbox_h, d.bearing_rad}) {
      mix(&f, sizeof f);
    }
  }
  return h;
}

core::SampleKind KindOf(const HeldPayload& payload) {
  switch (payload.index()) {
    case 0: return core::SampleKind::kDetections;
    case 1: return core::SampleKind::kScan;
    default: return core::SampleKind::kLoopClosure;
  }
}

uint64_t SampleIdOf(const HeldSample& held) {
  if (const auto* scan = std::get_if<core::Scan>(&held.payload)) return scan->scan_id;
  if (const auto* closure = std::get_if<core::LoopClosure>(&held.payload)) return closure->keyframe_id;
  return held.keyframe_id;
}

}  // namespace placegraph::ingest
