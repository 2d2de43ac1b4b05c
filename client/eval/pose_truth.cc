#include "client/eval/pose_truth.h"

namespace placegraph::eval {

std::map<core::KeyframeRef, uint32_t> TrueRoomsAtPoses(const sim::World& world,
                                                       const std::vector<core::KeyframeInfo>& keyframes,
                                                       double search_radius_m) {
  const int radius_cells = static_cast<int>(search_radius_m / world.grid.resolution());
  std::map<core::KeyframeRef, uint32_t> rooms;
  for (const core::KeyframeInfo& k : keyframes) {
    const sim::CellIndex cell = world.grid.WorldToCell(k.pose.translation.head<2>());
    rooms[{k.robot_id, k.keyframe_id}] = world.labels.NearestLabel(cell, radius_cells);
  }
  return rooms;
}

}  // namespace placegraph::eval
