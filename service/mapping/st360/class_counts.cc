#include "service/mapping/st360/class_counts.h"

#include <algorithm>
#include <cassert>

namespace placegraph::mapping::st360 {

ClassCounts ClassCounts::FromDetections(const std::vector<core::Detection>& detections, float min_confidence) {
  ClassCounts counts;
  for (const core::Detection& d : detections) {
    if (d.class_id < core::kObjectClassCount && d.confidence >= min_confidence) counts.Add(d.class_id);
  }
  return counts;
}

ClassCounts ClassCounts::FromDense(const std::array<uint32_t, core::kObjectClassCount>& counts) {
  ClassCounts result;
  for (size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] > 0) result.Add(static_cast<uint16_t>(c), counts[c]);
  }
  return result;
}

void ClassCounts::Add(uint16_t class_id, uint32_t n) {
  assert(class_id < core::kObjectClassCount);
  if (n == 0) return;
  auto it = std::lower_bound(entries_.begin(), entries_.end(), class_id,
                             [](const ClassCount& e, uint16_t id) { return e.class_id < id; });
  if (it != entries_.end() && it->class_id == class_id) {
    it->count += n;
  } else {
    entries_.insert(it, ClassCount{class_id, n});
  }
  total_ += n;
}

void ClassCounts::MaxWith(const ClassCounts& other) {
  for (const ClassCount& e : other.entries_) {
    const uint32_t mine = count(e.class_id);
    if (e.count > mine) Add(e.class_id, e.count - mine);
  }
}

uint32_t ClassCounts::count(uint16_t class_id) const {
  auto it = std::lower_bound(entries_.begin(), entries_.end(), class_id,
                             [](const ClassCount& e, uint16_t id) { return e.class_id < id; });
  return it != entries_.end() && it->class_id == class_id ? it->count : 0;
}

std::array<uint32_t, core::kObjectClassCount> ClassCounts::ToDense() const {
  std::array<uint32_t, core::kObjectClassCount> dense{};
  for (const ClassCount& e : entries_) dense[e.class_id] = e.count;
  return dense;
}

}  // namespace placegraph::mapping::st360
