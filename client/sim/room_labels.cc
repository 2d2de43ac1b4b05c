#include "client/sim/room_labels.h"

#include <algorithm>
#include <cmath>

#include "client/sim/grey_image.h"
#include "client/sim/grid_io.h"

namespace placegraph::sim {

uint32_t RoomLabelImage::NearestLabel(CellIndex c, int radius_cells) const {
  if (uint32_t l = LabelAt(c); l != 0) return l;
  for (int r = 1; r <= radius_cells; ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      const int step = (dy == -r || dy == r) ? 1 : 2 * r;  // only the ring's border
      for (int dx = -r; dx <= r; dx += step) {
        if (uint32_t l = LabelAt(CellIndex{c.x + dx, c.y + dy}); l != 0) return l;
      }
    }
  }
  return 0;
}

uint32_t RoomLabelImage::max_label() const {
  return labels_.empty() ? 0 : *std::max_element(labels_.begin(), labels_.end());
}

RoomLabelImage LabelComponents(const std::vector<uint8_t>& mask, const GridGeometry& geometry,
                               double min_area_m2) {
  RoomLabelImage result(geometry);
  std::vector<uint32_t>& labels = result.mutable_labels();
  const double cell_area = geometry.resolution * geometry.resolution;
  const size_t min_cells = static_cast<size_t>(std::ceil(min_area_m2 / cell_area - 1e-9));
  constexpr uint32_t kVisited = UINT32_MAX;
  std::vector<size_t> component;
  std::vector<size_t> stack;
  uint32_t next_label = 1;
  for (size_t seed = 0; seed < mask.size(); ++seed) {
    if (mask[seed] == 0 || labels[seed] != 0) continue;
    component.clear();
    stack.assign(1, seed);
    labels[seed] = kVisited;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      component.push_back(i);
      const CellIndex c = geometry.CellAt(i);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const CellIndex n{c.x + dx, c.y + dy};
          if (!geometry.Contains(n)) continue;
          const size_t j = geometry.Index(n);
          if (mask[j] != 0 && labels[j] == 0) {
            labels[j] = kVisited;
            stack.push_back(j);
          }
        }
      }
    }
    // Too small a component is noise; it keeps the visited mark until the final sweep.
    if (component.size() >= min_cells) {
      for (size_t i : component) labels[i] = next_label;
      ++next_label;
    }
  }
  for (uint32_t& l : labels) {
    if (l == kVisited) l = 0;
  }
  return result;
}

Result<RoomLabelImage> LoadGroundTruthRooms(const std::filesystem::path& path, const GridGeometry& geometry) {
  Result<GreyImage> image = ReadGreyImage(path);
  if (!image.ok()) return image.status();
  if (image->width != geometry.width || image->height != geometry.height) {
    return InvalidArgument("ground truth '" + path.string() + "' is " + std::to_string(image->width) + "x" +
                           std::to_string(image->height) + " pixels, the map " +
                           std::to_string(geometry.width) + "x" + std::to_string(geometry.height));
  }
  std::vector<uint8_t> mask(geometry.num_cells(), 0);
  for (int row = 0; row < image->height; ++row) {
    for (int col = 0; col < image->width; ++col) {
      if (image->at(col, row) > kGroundTruthFreeAbove) mask[geometry.Index(CellOfPixel(*image, col, row))] = 1;
    }
  }
  return LabelComponents(mask, geometry, kMinRoomAreaM2);
}

std::vector<Room> RoomsForLabels(const RoomLabelImage& labels, RoomKind kind, const std::string& prefix) {
  std::vector<Room> rooms;
  const uint32_t n = labels.max_label();
  for (uint32_t l = 1; l <= n; ++l) rooms.push_back({l, kind, prefix + "-" + std::to_string(l)});
  return rooms;
}

}  // namespace placegraph::sim
