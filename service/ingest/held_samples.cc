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
  } else if (const auto* v = std::get_if<core::CategoryVector>(&sample.payload)) {
    bytes += v->probabilities.size() * sizeof(float);
  }
  return bytes;
}

}  // namespace

const std::string& SenderOf(const HeldSample& sample) {
  return std::visit([](const auto& payload) -> const std::string& { return payload.robot_id; },
                    sample.payload);
}

HoldOutcome HeldSamples::Hold(HeldSample sample) {
  HoldOutcome outcome;
  const size_t bytes = BytesOf(sample);
  if (bytes > bounds_.bytes_per_robot || bytes > bounds_.bytes || bounds_.samples_per_robot == 0 ||
      bounds_.samples == 0) {
    return outcome;
  }
  const Sender sender{sample.map_id, SenderOf(sample)};
  const auto sender_full = [&] {
    auto it = per_robot_.find(sender);
    return it != per_robot_.end() && (it->second.samples + 1 > bounds_.samples_per_robot ||
                                      it->second.bytes + bytes > bounds_.bytes_per_robot);
  };
  while (sender_full()) {
    outcome.released.push_back(Remove(per_robot_.at(sender).by_age.begin()->second));
  }
  while (total_.samples + 1 > bounds_.samples || total_.bytes + bytes > bounds_.bytes) {
    const bool by_bytes = total_.bytes + bytes > bounds_.bytes;
    outcome.released.push_back(Remove(per_robot_.at(Heaviest(by_bytes)).by_age.begin()->second));
  }
  Usage& robot = per_robot_[sender];
  robot.samples += 1;
  robot.bytes += bytes;
  total_.samples += 1;
  total_.bytes += bytes;
  const uint64_t order = next_order_++;
  Key key{sample.map_id, sample.robot_id, sample.keyframe_id};
  auto it = samples_.emplace(std::move(key), Entry{std::move(sample), order, bytes});
  robot.by_age.emplace(order, it);
  outcome.held = true;
  return outcome;
}

const HeldSamples::Sender& HeldSamples::Heaviest(bool by_bytes) const {
  auto heaviest = per_robot_.begin();
  for (auto it = per_robot_.begin(); it != per_robot_.end(); ++it) {
    if ((by_bytes ? it->second.bytes : it->second.samples) >
        (by_bytes ? heaviest->second.bytes : heaviest->second.samples)) {
      heaviest = it;
    }
  }
  return heaviest->first;
}

HeldSample HeldSamples::Remove(Samples::iterator it) {
  Entry& entry = it->second;
  total_.samples -= 1;
  total_.bytes -= entry.bytes;
  auto robot = per_robot_.find({entry.sample.map_id, SenderOf(entry.sample)});
  if (robot != per_robot_.end()) {
    robot->second.samples -= 1;
    robot->second.bytes -= entry.bytes;
    robot->second.by_age.erase(entry.order);
    if (robot->second.samples == 0) per_robot_.erase(robot);
  }
  HeldSample sample = std::move(entry.sample);
  samples_.erase(it);
  return sample;
}

const core::DetectionSet* HeldSamples::FindDetections(const std::string& map_id,
                                                      const std::string& robot_id,
                                                      uint64_t keyframe_id) const {
  auto [first, last] = samples_.equal_range({map_id, robot_id, keyframe_id});
  for (auto it = first; it != last; ++it) {
    if (const auto* d = std::get_if<core::DetectionSet>(&it->second.sample.payload)) return d;
  }
  return nullptr;
}

std::vector<HeldSample> HeldSamples::TakeUpTo(const std::string& map_id,
                                              const std::string& robot_id, uint64_t keyframe_id) {
  std::vector<HeldSample> taken;
  auto it = samples_.lower_bound({map_id, robot_id, 0});
  while (it != samples_.end() && std::get<0>(it->first) == map_id &&
         std::get<1>(it->first) == robot_id && std::get<2>(it->first) <= keyframe_id) {
    taken.push_back(Remove(it++));
  }
  return taken;
}

std::vector<HeldSample> HeldSamples::TakeHeldBefore(
    int64_t held_before_ns, const std::function<bool(const std::string&, const std::string&)>& stale) {
  std::vector<HeldSample> taken;
  for (auto it = samples_.begin(); it != samples_.end();) {
    const HeldSample& held = it->second.sample;
    if (held.held_since_ns < held_before_ns && stale(held.map_id, held.robot_id)) {
      taken.push_back(Remove(it++));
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
    case 2: return core::SampleKind::kLoopClosure;
    default: return core::SampleKind::kCategoryVector;
  }
}

uint64_t SampleIdOf(const HeldSample& held) {
  if (const auto* scan = std::get_if<core::Scan>(&held.payload)) return scan->scan_id;
  if (const auto* closure = std::get_if<core::LoopClosure>(&held.payload)) return closure->keyframe_id;
  return held.keyframe_id;
}

}  // namespace placegraph::ingest
