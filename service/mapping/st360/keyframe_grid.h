// Keyframe positions bucketed in square cells with a fixed capacity per cell (the oldest entry
// leaves a full cell first), so a query near a point costs the same however large the map grows.
// The scene reference selector and the local consistency filter query it.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_GRID_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_GRID_H_

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "service/mapping/st360/block_grid.h"

namespace placegraph::mapping::st360 {

class KeyframeGrid {
 public:
  struct Entry {
    uint32_t seq = 0;  // the segmenter's keyframe number
    // Unaligned: 24 bytes an entry instead of 32 (the grids hold most keyframes of a map).
    Eigen::Matrix<double, 2, 1, Eigen::DontAlign> position = Eigen::Vector2d::Zero();
  };

  KeyframeGrid(double cell_size_m, int capacity_per_cell) : cell_size_(cell_size_m), capacity_(capacity_per_cell) {}

  // Returns the entry a full cell let go to make room, if any.
  std::optional<uint32_t> Insert(uint32_t seq, const Eigen::Vector2d& position);

  // Calls f(entry) for every stored entry within `radius` of `p` (any order).
  template <typename F>
  void ForEachNear(const Eigen::Vector2d& p, double radius, F&& f) const {
    const GridCell lo = GridCell::Of(p - Eigen::Vector2d(radius, radius), cell_size_);
    const GridCell hi = GridCell::Of(p + Eigen::Vector2d(radius, radius), cell_size_);
    const double r2 = radius * radius;
    cells_.ForEachIn(lo, hi, [&](const Cell& cell) {
      for (uint32_t i = 0; i < cell.size; ++i) {
        const Entry& e = cell.entries[i];
        if ((e.position - p).squaredNorm() <= r2) f(e);
      }
    });
  }

 private:
  // 16 bytes, not a vector's 32: most cells of a growing map hold a keyframe or two.
  struct Cell {
    std::unique_ptr<Entry[]> entries;  // `size` of them, room for Allocated(size); a ring once full
    uint32_t size = 0;
    uint32_t next = 0;  // once full, the oldest entry
  };
  // Entries a cell of `size` has room for: powers of two up to the capacity.
  uint32_t Allocated(uint32_t size) const;

  double cell_size_;
  int capacity_;
  BlockGrid<Cell> cells_;
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_KEYFRAME_GRID_H_
