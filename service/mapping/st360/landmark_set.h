// A keyframe's landmark ids kept compactly: ascending ids as runs of consecutive ids (a tracker
// numbers the landmarks it creates together consecutively), each run two varints in one heap
// block. The keyframe store keeps one per keyframe; the co-visibility test reads them in place.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_LANDMARK_SET_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_LANDMARK_SET_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace placegraph::mapping::st360 {

class LandmarkSet {
 public:
  LandmarkSet() = default;
  // `ids` ascending and duplicate-free (NormalizedLandmarkIds).
  explicit LandmarkSet(std::span<const uint64_t> ids);

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // Bytes on the heap (the encoded runs).
  size_t encoded_bytes() const { return bytes_; }
  std::vector<uint64_t> ids() const;
  // Frees the block: the set is empty afterwards.
  void Release();

  // Ids in both sets.
  static size_t CommonCount(const LandmarkSet& a, const LandmarkSet& b);

  // Reads the runs of consecutive ids, ascending, decoding in place.
  class RunCursor {
   public:
    explicit RunCursor(const LandmarkSet& set) : p_(set.data_.get()), end_(p_ + set.bytes_) { Advance(); }
    bool done() const { return done_; }
    uint64_t first() const { return first_; }
    uint64_t last() const { return last_; }  // inclusive: a run may end at the largest id
    void Advance() {
      if (p_ == end_) {
        done_ = true;
        return;
      }
      // Only a run before another ends below the largest id, so last_ + 1 does not wrap.
      first_ = (started_ ? last_ + 1 : 0) + ReadVarint(p_);
      last_ = first_ + ReadVarint(p_);
      started_ = true;
    }

   private:
    const uint8_t* p_;
    const uint8_t* end_;
    uint64_t first_ = 0;
    uint64_t last_ = 0;
    bool started_ = false;
    bool done_ = false;
  };

 private:
  static uint64_t ReadVarint(const uint8_t*& p) {
    uint64_t v = 0;
    for (int shift = 0;; shift += 7) {
      const uint8_t b = *p++;
      v |= static_cast<uint64_t>(b & 0x7f) << shift;
      if ((b & 0x80) == 0) return v;
    }
  }

  std::unique_ptr<uint8_t[]> data_;
  uint32_t bytes_ = 0;
  uint32_t size_ = 0;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_LANDMARK_SET_H_
