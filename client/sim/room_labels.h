// Ground-truth rooms: a label per cell (0 = no room) on the occupancy grid's geometry, and
// the list of rooms. Evaluation and the simulator's keyframe ground truth read it.
#ifndef PLACEGRAPH_CLIENT_SIM_ROOM_LABELS_H_
#define PLACEGRAPH_CLIENT_SIM_ROOM_LABELS_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "client/sim/grid_geometry.h"
#include "service/core/status.h"

namespace placegraph::sim {

enum class RoomKind : uint8_t {
  kRoom = 0,
  kCorridor,
  kUnknown,  // ground truth that does not tell rooms from corridors (the benchmark plans)
};

struct Room {
  uint32_t label = 0;  // its cells' value in the label image, 1..N
  RoomKind kind = RoomKind::kUnknown;
  std::string name;    // "room-3", "corridor", ...
};

class RoomLabelImage {
 public:
  RoomLabelImage() = default;
  explicit RoomLabelImage(const GridGeometry& geometry) : geometry_(geometry), labels_(geometry.num_cells(), 0) {}

  const GridGeometry& geometry() const { return geometry_; }
  // 0 outside the grid.
  uint32_t LabelAt(CellIndex c) const { return geometry_.Contains(c) ? labels_[geometry_.Index(c)] : 0; }
  uint32_t LabelAt(const Eigen::Vector2d& p) const { return LabelAt(geometry_.WorldToCell(p)); }
  void set(CellIndex c, uint32_t label) { labels_[geometry_.Index(c)] = label; }
  // The label of the nearest labelled cell within `radius_cells` (Chebyshev rings, first
  // hit in scan order), or 0: a pose on an unlabelled door line still gets its room.
  uint32_t NearestLabel(CellIndex c, int radius_cells) const;

  uint32_t max_label() const;
  const std::vector<uint32_t>& labels() const { return labels_; }
  std::vector<uint32_t>& mutable_labels() { return labels_; }
  friend bool operator==(const RoomLabelImage&, const RoomLabelImage&) = default;

 private:
  GridGeometry geometry_;
  std::vector<uint32_t> labels_;  // row-major, row 0 at the bottom
};

// Labels the 8-connected components of `mask` (one byte per cell of `geometry`, non-zero
// = inside) in row-major order; components smaller than `min_area_m2` stay 0 (noise).
RoomLabelImage LabelComponents(const std::vector<uint8_t>& mask, const GridGeometry& geometry,
                               double min_area_m2);

inline constexpr int kGroundTruthFreeAbove = 250;  // the benchmark: free when pixel > 250
inline constexpr double kMinRoomAreaM2 = 1.0;

// Reads a benchmark `<name>_gt_segmentation.png`: pixels > 250 are free, door lines are
// black; each 8-connected free component of at least 1 m² is one room. `geometry` is the
// map's and must match the image size (INVALID_ARGUMENT otherwise, naming the file).
Result<RoomLabelImage> LoadGroundTruthRooms(const std::filesystem::path& path, const GridGeometry& geometry);

// One Room per label 1..max_label, all of `kind`, named "<prefix>-<label>".
std::vector<Room> RoomsForLabels(const RoomLabelImage& labels, RoomKind kind, const std::string& prefix);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_ROOM_LABELS_H_
