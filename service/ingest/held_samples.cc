#include "service/ingest/held_samples.h"

#include <utility>

namespace placegraph::ingest {

bool HeldSamples::Hold(HeldSample sample) {
  size_t& robot_count = per_robot_[{sample.map_id, sample.robot_id}];
  if (samples_.size() >= max_total_ || robot_count >= max_per_robot_) {
    if (robot_count == 0) per_robot_.erase({sample.map_id, sample.robot_id});
    return false;
  }
  ++robot_count;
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
  auto it = per_robot_.find({sample.map_id, sample.robot_id});
  if (it != per_robot_.end() && --it->second == 0) per_robot_.erase(it);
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

std::vector<HeldSample> HeldSamples::TakeHeldBefore(int64_t held_before_ns) {
  std::vector<HeldSample> taken;
  for (auto it = samples_.begin(); it != samples_.end();) {
    if (it->second.held_since_ns < held_before_ns) {
      Forget(it->second);
      taken.push_back(std::move(it->second));
      it = samples_.erase(it);
    } else {
      ++it;
    }
  }
  return taken;
}

}  // namespace placegraph::ingest
