#include "service/mapping/st360/change_log.h"

#include <utility>

namespace placegraph::mapping::st360 {

using Kind = core::PlaceChange::Kind;

void ChangeLog::Add(Kind kind, uint64_t id, uint64_t merged_into) {
  auto seen = [&](Kind k) { return seen_.count({k, id, 0}) > 0; };
  if (kind == Kind::kPlaceUpdated && (seen(Kind::kPlaceCreated) || seen(Kind::kPlaceUpdated))) return;
  if (kind == Kind::kEdgeUpdated && (seen(Kind::kEdgeCreated) || seen(Kind::kEdgeUpdated))) return;
  if (!seen_.insert({kind, id, merged_into}).second) return;
  changes_.push_back({kind, id, merged_into, {}});
}

void ChangeLog::KeyframeAssigned(uint64_t place, const core::KeyframeRef& keyframe) {
  changes_.push_back({Kind::kKeyframeAssigned, place, 0, keyframe});
}

std::vector<core::PlaceChange> ChangeLog::Take() {
  seen_.clear();
  return std::exchange(changes_, {});
}

}  // namespace placegraph::mapping::st360
