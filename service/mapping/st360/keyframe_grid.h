// Keyframe positions bucketed in square cells with a fixed capacity per cell (the oldest entry
// leaves a full cell first), so a query near a point costs the same however large the map grows.
// The scene reference selector and the local consistency filter query it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_GRID_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_GRID_H_

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace placegraph::mapping::st360 {

// A cell of a square grid with its origin at (0, 0), packed into one key.
struct GridCell {
  int32_t x = 0;
  int32_t y = 0;
  static GridCell Of(const Eigen::Vector2d& p, double cell_size) {
    return {static_cast<int32_t>(std::floor(p.x() / cell_size)), static_cast<int32_t>(std::floor(p.y() / cell_size))};
  }
  uint64_t key() const { return (static_cast<uint64_t>(static_cast<uint32_t>(x)) << 32) | static_cast<uint32_t>(y); }
};

class KeyframeGrid {
 public:
  struct Entry {
    uint32_t seq = 0;  // the segmenter's keyframe number
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
  };

  KeyframeGrid(double cell_size_m, int capacity_per_cell) : cell_size_(cell_size_m), capacity_(capacity_per_cell) {}

  void Insert(uint32_t seq, const Eigen::Vector2d& position);

  // Calls f(entry) for every stored entry within `radius` of `p` (any order).
  template <typename F>
  void ForEachNear(const Eigen::Vector2d& p, double radius, F&& f) const {
    const GridCell lo = GridCell::Of(p - Eigen::Vector2d(radius, radius), cell_size_);
    const GridCell hi = GridCell::Of(p + Eigen::Vector2d(radius, radius), cell_size_);
    const double r2 = radius * radius;
    for (int32_t x = lo.x; x <= hi.x; ++x) {
      for (int32_t y = lo.y; y <= hi.y; ++y) {
        auto it = cells_.find(GridCell{x, y}.key());
        if (it == cells_.end()) continue;
        for (const Entry& e : it->second.entries) {
          if ((e.position - p).squaredNorm() <= r2) f(e);
        }
      }
    }
  }

 private:
  struct Cell {
    std::vector<Entry> entries;  // a ring once full: `next` is the oldest
    size_t next = 0;
  };

  double cell_size_;
  int capacity_;
  std::unordered_map<uint64_t, Cell> cells_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_GRID_H_
