// Loop-closure correction (360ST §III-F 3): a closure between keyframes in two places that pass
// the change test joins the current keyframe's place into the matched one. Closures naming a
// keyframe not yet decided wait (a bounded number) and are retried after each call.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_LOOP_CLOSURE_CORRECTION_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_LOOP_CLOSURE_CORRECTION_H_

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <utility>

#include "service/mapping/st360/keyframe_store.h"
#include "service/mapping/st360/place_graph_builder.h"
#include "service/mapping/st360/st360_options.h"

namespace placegraph::mapping::st360 {

class LoopClosureCorrection {
 public:
  using PChange = std::function<double(uint32_t current, uint32_t reference)>;
  using Separated = std::function<bool(uint64_t a, uint64_t b)>;  // a doorway lies between two places
  using Merge = std::function<void(uint64_t source, uint64_t target)>;

  // Keeps references to the store and the graph, which must outlive it.
  LoopClosureCorrection(const LoopClosureMergeOptions& options, const KeyframeStore& store,
                        const PlaceGraphBuilder& graph, PChange p_change, Separated separated);

  // A closure from keyframe `current` to `matched` (different seqs): applied through `merge` when
  // both are decided, else kept (the oldest dropped past kMaxWaiting).
  void Offer(uint32_t current, uint32_t matched, const Merge& merge);
  // Applies every kept closure whose keyframes are decided now.
  void Retry(const Merge& merge);
  // Every keyframe is decided (Flush): the kept closures can never apply.
  void Clear() { waiting_.clear(); }

  static constexpr size_t kMaxWaiting = 256;

 private:
  // False while a keyframe is undecided; true once judged (merged or not).
  bool Apply(uint32_t current, uint32_t matched, const Merge& merge) const;

  LoopClosureMergeOptions options_;
  const KeyframeStore& store_;
  const PlaceGraphBuilder& graph_;
  PChange p_change_;
  Separated separated_;
  std::deque<std::pair<uint32_t, uint32_t>> waiting_;  // (current, matched) seqs
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_LOOP_CLOSURE_CORRECTION_H_
