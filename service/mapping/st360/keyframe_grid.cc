#include "service/mapping/st360/keyframe_grid.h"

namespace placegraph::mapping::st360 {

void KeyframeGrid::Insert(uint32_t seq, const Eigen::Vector2d& position) {
  Cell& cell = cells_.At(GridCell::Of(position, cell_size_));
  if (cell.entries.size() < static_cast<size_t>(capacity_)) {
    cell.entries.push_back({seq, position});
    return;
  }
  cell.entries[cell.next] = {seq, position};
  cell.next = (cell.next + 1) % cell.entries.size();
}

}  // namespace placegraph::mapping::st360
