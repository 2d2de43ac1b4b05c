#include "client/eval/mapped_run.h"

namespace placegraph::eval {

std::vector<ScoredKeyframe> JoinTruth(const std::vector<core::KeyframeRef>& order,
                                      const std::map<core::KeyframeRef, uint32_t>& true_rooms,
                                      const MappedRun& map) {
  std::vector<ScoredKeyframe> scored;
  scored.reserve(order.size());
  for (const core::KeyframeRef& ref : order) {
    ScoredKeyframe k;
    if (auto it = true_rooms.find(ref); it != true_rooms.end()) k.true_room = it->second;
    if (auto it = map.place_of.find(ref); it != map.place_of.end()) k.place_id = it->second;
    scored.push_back(k);
  }
  return scored;
}

}  // namespace placegraph::eval
