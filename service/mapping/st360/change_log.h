// What one segmenter call changed, each change once and in order, for the daemon's persistence
// and map events. The place graph builder writes it; the segmenter hands it out.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_CHANGE_LOG_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_CHANGE_LOG_H_

#include <cstdint>
#include <set>
#include <tuple>
#include <vector>

#include "service/core/place_graph.h"

namespace placegraph::mapping::st360 {

class ChangeLog {
 public:
  // An update of something created or updated earlier in the same log is dropped; a merge is
  // logged again when the place it points to changes.
  void Add(core::PlaceChange::Kind kind, uint64_t id, uint64_t merged_into = 0);
  // kKeyframeAssigned: `keyframe` was decided or moved into place `place`; logged every time.
  void KeyframeAssigned(uint64_t place, const core::KeyframeRef& keyframe);
  std::vector<core::PlaceChange> Take();
  bool empty() const { return changes_.empty(); }

 private:
  std::vector<core::PlaceChange> changes_;
  std::set<std::tuple<core::PlaceChange::Kind, uint64_t, uint64_t>> seen_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_CHANGE_LOG_H_
