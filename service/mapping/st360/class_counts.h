// The 80-class object count vector of one keyframe or place (360ST §III-C), stored sparsely:
// most keyframes see a handful of classes. Semantic distance and place semantics read it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_CLASS_COUNTS_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_CLASS_COUNTS_H_

#include <array>
#include <cstdint>
#include <vector>

#include "service/core/ingest_messages.h"
#include "service/core/place_graph.h"

namespace placegraph::mapping::st360 {

struct ClassCount {
  uint16_t class_id = 0;
  uint32_t count = 0;
  friend bool operator==(const ClassCount&, const ClassCount&) = default;
};

class ClassCounts {
 public:
  ClassCounts() = default;

  // One per detection of a COCO class (id < 80) at or above `min_confidence`; other ids are not
  // counted (a detector with more classes than the wire's 80 is not ours to interpret).
  static ClassCounts FromDetections(const std::vector<core::Detection>& detections, float min_confidence);
  static ClassCounts FromDense(const std::array<uint32_t, core::kObjectClassCount>& counts);

  // Adds `n` objects of a class (id < 80).
  void Add(uint16_t class_id, uint32_t n = 1);
  // Per class, the larger of the two counts.
  void MaxWith(const ClassCounts& other);

  uint32_t count(uint16_t class_id) const;
  uint32_t total() const { return total_; }
  bool empty() const { return total_ == 0; }
  // Ascending class id, every count > 0.
  const std::vector<ClassCount>& entries() const { return entries_; }
  std::array<uint32_t, core::kObjectClassCount> ToDense() const;

  friend bool operator==(const ClassCounts&, const ClassCounts&) = default;

 private:
  std::vector<ClassCount> entries_;
  uint32_t total_ = 0;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_CLASS_COUNTS_H_
