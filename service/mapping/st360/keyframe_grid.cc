#include "service/mapping/st360/keyframe_grid.h"

#include <algorithm>
#include <bit>

namespace placegraph::mapping::st360 {

uint32_t KeyframeGrid::Allocated(uint32_t size) const {
  return size == 0 ? 0 : std::min(std::bit_ceil(size), static_cast<uint32_t>(capacity_));
}

std::optional<uint32_t> KeyframeGrid::Insert(uint32_t seq, const Eigen::Vector2d& position) {
  Cell& cell = cells_.At(GridCell::Of(position, cell_size_));
  if (cell.size < static_cast<uint32_t>(capacity_)) {
    if (cell.size == Allocated(cell.size)) {  // no room left: double it
      auto grown = std::make_unique<Entry[]>(Allocated(cell.size + 1));
      std::copy(cell.entries.get(), cell.entries.get() + cell.size, grown.get());
      cell.entries = std::move(grown);
    }
    cell.entries[cell.size++] = {seq, position};
    return std::nullopt;
  }
  const uint32_t evicted = cell.entries[cell.next].seq;
  cell.entries[cell.next] = {seq, position};
  cell.next = (cell.next + 1) % cell.size;
  return evicted;
}

}  // namespace placegraph::mapping::st360
