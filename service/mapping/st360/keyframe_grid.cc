#include "service/mapping/st360/keyframe_grid.h"

namespace placegraph::mapping::st360 {

std::optional<uint32_t> KeyframeGrid::Insert(uint32_t seq, const Eigen::Vector2d& position) {
  Cell& cell = cells_.At(GridCell::Of(position, cell_size_));
  if (cell.entries.size() < static_cast<size_t>(capacity_)) {
    cell.entries.push_back({seq, position});
    return std::nullopt;
  }
  const uint32_t evicted = cell.entries[cell.next].seq;
  cell.entries[cell.next] = {seq, position};
  cell.next = (cell.next + 1) % cell.entries.size();
  return evicted;
}

}  // namespace placegraph::mapping::st360
