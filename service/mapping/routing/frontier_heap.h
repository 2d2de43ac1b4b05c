// The search frontier of RouteSearch: a 4-ary min-heap of node indices keyed by cost, with
// decrease-key, so a node is queued once however often it is relaxed (a lazy heap holds one entry
// per relaxation). Positions are kept per node; Clear() costs the entries left, not the graph.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ROUTING_FRONTIER_HEAP_H_
#define PLACEGRAPH_SERVICE_MAPPING_ROUTING_FRONTIER_HEAP_H_

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace placegraph::mapping::routing {

class FrontierHeap {
 public:
  // Node indices below `nodes` may be queued; grows, never shrinks.
  void Reserve(size_t nodes) {
    if (position_.size() < nodes) position_.resize(nodes, kAbsent);
  }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  bool Contains(uint32_t node) const { return position_[node] != kAbsent; }
  double MinKey() const { return heap_.front().key; }
  uint32_t MinNode() const { return heap_.front().node; }  // not empty: the node PopMin takes next

  // Queues `node` with `key`, or lowers its key when it is queued with a higher one.
  void PushOrDecrease(uint32_t node, double key) {
    uint32_t i = position_[node];
    if (i == kAbsent) {
      i = static_cast<uint32_t>(heap_.size());
      heap_.push_back({key, node});
    } else if (key < heap_[i].key) {
      heap_[i].key = key;
    } else {
      return;
    }
    SiftUp(i, {key, node});
  }

  // Takes the node of least key off (not empty: asserted).
  uint32_t PopMin() {
    assert(!heap_.empty());
    const uint32_t top = heap_.front().node;
    position_[top] = kAbsent;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) SiftDown(0, last);
    return top;
  }

  // Forgets every queued node.
  void Clear() {
    for (const Entry& e : heap_) position_[e.node] = kAbsent;
    heap_.clear();
  }

 private:
  static constexpr uint32_t kAbsent = 0xFFFFFFFFu;
  static constexpr uint32_t kArity = 4;  // four 16-byte children: one cache line per level
  struct Entry {
    double key;
    uint32_t node;
  };

  // Moves the hole at i up to where `e` belongs and puts it there.
  void SiftUp(uint32_t i, Entry e) {
    while (i > 0) {
      const uint32_t parent = (i - 1) / kArity;
      if (!(e.key < heap_[parent].key)) break;
      Place(i, heap_[parent]);
      i = parent;
    }
    Place(i, e);
  }

  // Moves the hole at i down to where `e` belongs and puts it there.
  void SiftDown(uint32_t i, Entry e) {
    const uint32_t n = static_cast<uint32_t>(heap_.size());
    for (;;) {
      const uint32_t first = i * kArity + 1;
      if (first >= n) break;
      uint32_t best = first;
      if (first + kArity <= n) {
        // All four children: a branch-free tournament (the comparisons are coin flips a branch
        // predictor misses half the time); ties go to the lower slot, as the scan below does.
        const Entry* c = heap_.data() + first;
        const uint32_t low = c[1].key < c[0].key ? 1 : 0;
        const uint32_t high = c[3].key < c[2].key ? 3 : 2;
        best = first + (c[high].key < c[low].key ? high : low);
      } else {
        for (uint32_t c = first + 1; c < n; ++c) {
          if (heap_[c].key < heap_[best].key) best = c;
        }
      }
      if (!(heap_[best].key < e.key)) break;
      Place(i, heap_[best]);
      i = best;
    }
    Place(i, e);
  }

  void Place(uint32_t i, Entry e) {
    heap_[i] = e;
    position_[e.node] = i;
  }

  std::vector<Entry> heap_;
  std::vector<uint32_t> position_;  // per node: its slot in heap_, kAbsent when not queued
};

}  // namespace placegraph::mapping::routing

#endif  // PLACEGRAPH_SERVICE_MAPPING_ROUTING_FRONTIER_HEAP_H_
