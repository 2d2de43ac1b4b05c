#include "service/mapping/st360/landmark_set.h"

#include <algorithm>
#include <cassert>
#include <cstring>

namespace placegraph::mapping::st360 {
namespace {

void AppendVarint(std::vector<uint8_t>& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<uint8_t>(v));
}

}  // namespace

LandmarkSet::LandmarkSet(std::span<const uint64_t> ids) {
  assert(std::is_sorted(ids.begin(), ids.end()));
  assert(std::adjacent_find(ids.begin(), ids.end()) == ids.end());
  if (ids.empty()) return;
  std::vector<uint8_t> out;
  uint64_t next = 0;  // one past the previous run (no run follows one ending at the largest id)
  for (size_t i = 0; i < ids.size();) {
    size_t j = i + 1;
    while (j < ids.size() && ids[j] == ids[j - 1] + 1) ++j;
    AppendVarint(out, ids[i] - next);
    AppendVarint(out, j - i - 1);
    next = ids[j - 1] + 1;
    i = j;
  }
  data_ = std::make_unique<uint8_t[]>(out.size());
  std::memcpy(data_.get(), out.data(), out.size());
  bytes_ = static_cast<uint32_t>(out.size());
  size_ = static_cast<uint32_t>(ids.size());
}

std::vector<uint64_t> LandmarkSet::ids() const {
  std::vector<uint64_t> ids;
  ids.reserve(size_);
  for (RunCursor run(*this); !run.done(); run.Advance()) {
    for (uint64_t id = run.first();; ++id) {
      ids.push_back(id);
      if (id == run.last()) break;
    }
  }
  return ids;
}

void LandmarkSet::Release() {
  data_.reset();
  bytes_ = 0;
  size_ = 0;
}

size_t LandmarkSet::CommonCount(const LandmarkSet& a, const LandmarkSet& b) {
  if (a.empty() || b.empty()) return 0;
  size_t common = 0;
  RunCursor x(a), y(b);
  while (!x.done() && !y.done()) {
    const uint64_t lo = std::max(x.first(), y.first()), hi = std::min(x.last(), y.last());
    if (lo <= hi) common += hi - lo + 1;
    // The run ending first can overlap nothing further.
    if (x.last() < y.last()) {
      x.Advance();
    } else {
      y.Advance();
    }
  }
  return common;
}

}  // namespace placegraph::mapping::st360
