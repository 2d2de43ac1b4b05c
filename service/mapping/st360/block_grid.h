// Cells of an unbounded square grid, stored sparsely in 4 x 4 blocks with one hash lookup per
// block, so a query over the few cells around a point stays in cache however large the map grows.
// KeyframeGrid and PlaceExtentIndex keep their cells in one.
#ifndef PLACEGRAPH_SERVICE_MAPPING_ST360_BLOCK_GRID_H_
#define PLACEGRAPH_SERVICE_MAPPING_ST360_BLOCK_GRID_H_

#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Core>

namespace placegraph::mapping::st360 {

// A cell of a square grid with its origin at (0, 0).
struct GridCell {
  int32_t x = 0;
  int32_t y = 0;
  static GridCell Of(const Eigen::Vector2d& p, double cell_size) {
    return {static_cast<int32_t>(std::floor(p.x() / cell_size)), static_cast<int32_t>(std::floor(p.y() / cell_size))};
  }
};

template <typename Cell>
class BlockGrid {
 public:
  // The cell, made (default-constructed) when it did not exist.
  Cell& At(GridCell c) {
    Block& block = blocks_[BlockKey(c)];
    block.occupied |= uint16_t{1} << Slot(c);
    return block.cells[Slot(c)];
  }
  // The cell, or nullptr when it was never made.
  Cell* Find(GridCell c) {
    auto it = blocks_.find(BlockKey(c));
    if (it == blocks_.end() || !(it->second.occupied & (uint16_t{1} << Slot(c)))) return nullptr;
    return &it->second.cells[Slot(c)];
  }

  // Calls f(cell) for every made cell with lo <= (x, y) <= hi, block by block.
  template <typename F>
  void ForEachIn(GridCell lo, GridCell hi, F&& f) const {
    for (int32_t bx = lo.x >> kBits; bx <= hi.x >> kBits; ++bx) {
      for (int32_t by = lo.y >> kBits; by <= hi.y >> kBits; ++by) {
        auto it = blocks_.find(Key(bx, by));
        if (it == blocks_.end()) continue;
        const Block& block = it->second;
        for (int32_t x = std::max(lo.x, bx << kBits); x <= std::min(hi.x, (bx << kBits) + kSide - 1); ++x) {
          for (int32_t y = std::max(lo.y, by << kBits); y <= std::min(hi.y, (by << kBits) + kSide - 1); ++y) {
            const int slot = Slot({x, y});
            if (block.occupied & (uint16_t{1} << slot)) f(block.cells[slot]);
          }
        }
      }
    }
  }

 private:
  static constexpr int kBits = 2;  // 4 x 4 cells a block
  static constexpr int32_t kSide = 1 << kBits;
  struct Block {
    std::array<Cell, kSide * kSide> cells{};
    uint16_t occupied = 0;  // bit i: cells[i] was made
  };
  static uint64_t Key(int32_t bx, int32_t by) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(bx)) << 32) | static_cast<uint32_t>(by);
  }
  static uint64_t BlockKey(GridCell c) { return Key(c.x >> kBits, c.y >> kBits); }
  // Arithmetic shifts floor negative coordinates too, so the slot is always in [0, 16).
  static int Slot(GridCell c) { return ((c.x & (kSide - 1)) << kBits) | (c.y & (kSide - 1)); }

  std::unordered_map<uint64_t, Block> blocks_;  // a node each: cells never move
};

}  // namespace placegraph::mapping::st360

#endif  // PLACEGRAPH_SERVICE_MAPPING_ST360_BLOCK_GRID_H_
