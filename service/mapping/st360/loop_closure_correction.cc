#include "service/mapping/st360/loop_closure_correction.h"

#include <iterator>

namespace placegraph::mapping::st360 {

LoopClosureCorrection::LoopClosureCorrection(const LoopClosureMergeOptions& options, const KeyframeStore& store,
                                             const PlaceGraphBuilder& graph, PChange p_change, Separated separated)
    : options_(options),
      store_(store),
      graph_(graph),
      p_change_(std::move(p_change)),
      separated_(std::move(separated)) {}

void LoopClosureCorrection::Offer(uint32_t current, uint32_t matched, const Merge& merge) {
  if (Apply(current, matched, merge)) return;
  if (waiting_.size() == kMaxWaiting) waiting_.pop_front();
  waiting_.emplace_back(current, matched);
}

void LoopClosureCorrection::Retry(const Merge& merge) {
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    it = Apply(it->first, it->second, merge) ? waiting_.erase(it) : std::next(it);
  }
}

bool LoopClosureCorrection::Apply(uint32_t current, uint32_t matched, const Merge& merge) const {
  const KeyframeRecord& a = store_[current];
  const KeyframeRecord& b = store_[matched];
  if (!a.decided || !b.decided) return false;
  if (!options_.enabled) return true;
  const uint64_t pa = graph_.Live(a.place);
  const uint64_t pb = graph_.Live(b.place);
  if (pa == 0 || pb == 0 || pa == pb || separated_(pa, pb)) return true;
  if (a.landmarks_released || b.landmarks_released) return true;  // too old to compare
  if (p_change_(current, matched) > options_.max_p_change) return true;
  merge(pa, pb);  // §III-F 3): the current keyframe's place joins the matched keyframe's place
  return true;
}

}  // namespace placegraph::mapping::st360
