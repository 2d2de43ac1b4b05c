#include "service/mapping/junction_layer/patrol_passes.h"

#include <algorithm>

namespace placegraph::mapping::junction_layer {

Status PatrolOptions::Validate() const {
  if (!(pass_radius_m > 0)) return InvalidArgument("pass_radius_m must be > 0");
  if (max_missed_passes < 1) return InvalidArgument("max_missed_passes must be >= 1");
  return Status::Ok();
}

const options::OptionTable<PatrolOptions>& PatrolOptionTable() {
  using O = PatrolOptions;
  using options::Field;
  static const options::OptionTable<O> table = {
      Field("pass_radius_m", &O::pass_radius_m, "a robot passes a junction while its straight scans lie this close"),
      Field("max_missed_passes", &O::max_missed_passes,
            "§1: a junction passed this many times in a row without being observed is removed"),
  };
  return table;
}

PatrolPasses::PatrolPasses(const PatrolOptions& options) : options_(options) {}

std::vector<EndedPass> PatrolPasses::Step(const std::string& robot, double odometer_m, int64_t stamp_ns, double yaw,
                                          const std::map<uint64_t, double>& distances, bool straight,
                                          std::optional<uint64_t> observed) {
  std::map<uint64_t, Pass>& ongoing = passes_[robot];
  std::vector<EndedPass> ended;
  for (auto it = ongoing.begin(); it != ongoing.end();) {
    if (distances.count(it->first)) {
      ++it;
      continue;
    }
    ended.push_back({it->first, it->second});
    it = ongoing.erase(it);
  }
  for (const auto& [cluster, distance] : distances) {
    auto it = ongoing.find(cluster);
    if (it == ongoing.end()) {
      it = ongoing.emplace(cluster, Pass{}).first;
      it->second.entry_yaw = yaw;
    }
    Pass& pass = it->second;
    if (observed == cluster) pass.observed = true;
    if (straight) pass.straight = true;
    pass.exit_yaw = yaw;
    if (distance < pass.closest_m) {
      pass.closest_m = distance;
      pass.odometer_m = odometer_m;
      pass.stamp_ns = stamp_ns;
    }
  }
  // An observation joins a cluster within d_max / 2 of it, which may lie beyond the pass radius:
  // the pass that made it still saw it.
  if (observed && !distances.count(*observed)) {
    Pass& pass = ongoing[*observed];
    pass.observed = true;
    pass.straight = true;
    if (pass.closest_m > 1e299) {
      pass.closest_m = options_.pass_radius_m;
      pass.odometer_m = odometer_m;
      pass.stamp_ns = stamp_ns;
      pass.entry_yaw = yaw;
    }
    pass.exit_yaw = yaw;
  }
  return ended;
}

void PatrolPasses::Merge(uint64_t from, uint64_t into) {
  for (auto& [robot, ongoing] : passes_) {
    auto it = ongoing.find(from);
    if (it == ongoing.end()) continue;
    Pass moved = it->second;
    ongoing.erase(it);
    auto [at, inserted] = ongoing.emplace(into, moved);
    if (!inserted) {
      at->second.observed = at->second.observed || moved.observed;
      at->second.straight = at->second.straight || moved.straight;
      if (moved.closest_m < at->second.closest_m) {
        at->second.closest_m = moved.closest_m;
        at->second.odometer_m = moved.odometer_m;
        at->second.stamp_ns = moved.stamp_ns;
      }
    }
  }
}

void PatrolPasses::Forget(uint64_t id) {
  for (auto& [robot, ongoing] : passes_) ongoing.erase(id);
}

}  // namespace placegraph::mapping::junction_layer
