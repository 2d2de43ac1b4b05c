#include "client/sim/building_generator.h"

#include <cmath>

#include "client/sim/building_layout.h"
#include "client/sim/corridor_lattice.h"
#include "client/sim/rng.h"

namespace placegraph::sim {
namespace {

constexpr uint64_t kLatticeStream = 1;
constexpr uint64_t kLayoutStream = 2;

int Cells(double metres, double resolution) { return static_cast<int>(std::lround(metres / resolution)); }

// Paints rooms, then corridors over them, then walls centred on every boundary between
// two labels (the outside counts as label 0), then opens the doors.
void Paint(const BuildingLayout& layout, int wall_cells, GeneratedBuilding& out) {
  const GridGeometry& g = out.grid.geometry();
  std::vector<uint32_t> label(g.num_cells(), 0);
  const auto fill = [&](const Rect& r, uint32_t value) {
    for (int y = r.y0; y < r.y1; ++y)
      for (int x = r.x0; x < r.x1; ++x) label[g.Index({x, y})] = value;
  };
  for (size_t k = 0; k < layout.rooms.size(); ++k) fill(layout.rooms[k].rect, static_cast<uint32_t>(k) + 2);
  for (const Rect& r : layout.corridors) fill(r, kCorridorLabel);

  const int before = wall_cells / 2;
  const int after = wall_cells - before;
  std::vector<uint8_t> wall(g.num_cells(), 0);
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const uint32_t here = label[g.Index({x, y})];
      // A boundary just left of / below (x, y): the wall spans [b - before, b + after).
      if (x > 0 && label[g.Index({x - 1, y})] != here) {
        for (int k = x - before; k < x + after; ++k)
          if (g.Contains({k, y})) wall[g.Index({k, y})] = 1;
      }
      if (y > 0 && label[g.Index({x, y - 1})] != here) {
        for (int k = y - before; k < y + after; ++k)
          if (g.Contains({x, k})) wall[g.Index({x, k})] = 1;
      }
    }
  }
  std::vector<uint32_t> door_label(g.num_cells(), 0);
  for (size_t r = 0; r < layout.rooms.size(); ++r) {
    const PlannedRoom& room = layout.rooms[r];
    if (room.door.size() == 0) continue;
    const bool along_x = room.door_side == Side::kTop || room.door_side == Side::kBottom;
    const int boundary = room.door_side == Side::kTop ? room.rect.y1 : room.door_side == Side::kBottom ? room.rect.y0
                       : room.door_side == Side::kRight ? room.rect.x1 : room.rect.x0;
    for (int t = room.door.begin; t < room.door.end; ++t) {
      for (int k = boundary - before; k < boundary + after; ++k) {
        const CellIndex c = along_x ? CellIndex{t, k} : CellIndex{k, t};
        wall[g.Index(c)] = 0;
        door_label[g.Index(c)] = static_cast<uint32_t>(r) + 2;
      }
    }
  }
  for (size_t i = 0; i < label.size(); ++i) {
    const uint32_t l = door_label[i] != 0 ? door_label[i] : wall[i] ? 0 : label[i];
    out.grid.mutable_cells()[i] = l != 0 ? CellState::kFree : CellState::kOccupied;
    out.labels.mutable_labels()[i] = l;
  }
}

}  // namespace

Status BuildingOptions::Validate() const {
  for (const auto& [value, name] : {std::pair{width_m, "width_m"}, std::pair{height_m, "height_m"},
                                    std::pair{resolution_m, "resolution_m"},
                                    std::pair{corridor_width_m, "corridor_width_m"},
                                    std::pair{room_depth_m, "room_depth_m"},
                                    std::pair{min_room_width_m, "min_room_width_m"},
                                    std::pair{door_width_m, "door_width_m"},
                                    std::pair{wall_thickness_m, "wall_thickness_m"},
                                    std::pair{outer_wall_thickness_m, "outer_wall_thickness_m"}}) {
    if (!(value > 0.0)) return InvalidArgument(std::string(name) + " must be > 0");
  }
  if (!(min_room_width_m <= max_room_width_m)) return InvalidArgument("min_room_width_m must be <= max_room_width_m");
  if (!(door_width_m + 2.0 * wall_thickness_m <= min_room_width_m)) {
    return InvalidArgument("door_width_m + 2 * wall_thickness_m must be <= min_room_width_m");
  }
  if (!(2.0 * wall_thickness_m < corridor_width_m)) {
    return InvalidArgument("2 * wall_thickness_m must be < corridor_width_m");
  }
  if (!(block_jitter >= 0.0 && block_jitter < 0.5)) return InvalidArgument("block_jitter must be in [0, 0.5)");
  if (!(interior_edge_probability >= 0.0 && interior_edge_probability <= 1.0)) {
    return InvalidArgument("interior_edge_probability must be in [0, 1]");
  }
  if (Cells(wall_thickness_m, resolution_m) < 1) return InvalidArgument("wall_thickness_m must be >= resolution_m");
  const int interior_x = Cells(width_m, resolution_m) - 2 * Cells(outer_wall_thickness_m, resolution_m);
  const int interior_y = Cells(height_m, resolution_m) - 2 * Cells(outer_wall_thickness_m, resolution_m);
  const int corridor = Cells(corridor_width_m, resolution_m);
  const int depth = Cells(room_depth_m, resolution_m);
  const int nx = CorridorLinesThatFit(interior_x, corridor, depth);
  const int ny = CorridorLinesThatFit(interior_y, corridor, depth);
  if (nx < 3 || ny < 3 || (nx - 2) * (ny - 2) < 2) {
    return InvalidArgument("the building must fit 3x3 corridor lines with two inner junctions (each line takes "
                           "corridor_width_m + 2 * room_depth_m; fits " + std::to_string(nx) + "x" +
                           std::to_string(ny) + ")");
  }
  return Status::Ok();
}

Result<GeneratedBuilding> GenerateBuilding(const BuildingOptions& o) {
  if (Status s = o.Validate(); !s.ok()) return s;
  const double res = o.resolution_m;
  const int width = Cells(o.width_m, res);
  const int height = Cells(o.height_m, res);
  const int outer = Cells(o.outer_wall_thickness_m, res);
  const Rect interior{outer, outer, width - outer, height - outer};

  Rng root(o.seed);
  Rng lattice_rng = root.Fork(kLatticeStream);
  LatticeParams lp;
  lp.interior_x = {interior.x0, interior.x1};
  lp.interior_y = {interior.y0, interior.y1};
  lp.corridor_cells = Cells(o.corridor_width_m, res);
  lp.room_depth_cells = Cells(o.room_depth_m, res);
  lp.block_jitter = o.block_jitter;
  lp.interior_edge_probability = o.interior_edge_probability;
  Result<CorridorLattice> lattice = DrawCorridorLattice(lp, lattice_rng);
  if (!lattice.ok()) return lattice.status();

  LayoutParams layout_params;
  layout_params.min_room_cells = Cells(o.min_room_width_m, res);
  layout_params.max_room_cells = Cells(o.max_room_width_m, res);
  layout_params.door_cells = Cells(o.door_width_m, res);
  layout_params.wall_cells = Cells(o.wall_thickness_m, res);
  Rng layout_rng = root.Fork(kLayoutStream);
  const BuildingLayout layout = LayOutRooms(*lattice, interior, layout_params, layout_rng);

  GridGeometry g;
  g.width = width;
  g.height = height;
  g.resolution = res;
  GeneratedBuilding out;
  out.grid = OccupancyGrid(g, CellState::kOccupied);
  out.labels = RoomLabelImage(g);
  Paint(layout, layout_params.wall_cells, out);

  out.rooms.push_back({kCorridorLabel, RoomKind::kCorridor, "corridor"});
  for (size_t k = 0; k < layout.rooms.size(); ++k) {
    const uint32_t label = static_cast<uint32_t>(k) + 2;
    out.rooms.push_back({label, RoomKind::kRoom, "room-" + std::to_string(label)});
  }
  for (int j = 0; j < lattice->ny(); ++j) {
    for (int i = 0; i < lattice->nx(); ++i) {
      const core::JunctionType type = lattice->TypeAt(i, j);
      if (type == core::JunctionType::kNone) continue;
      const Span& cx = lattice->columns[static_cast<size_t>(i)];
      const Span& cy = lattice->rows[static_cast<size_t>(j)];
      out.junctions.push_back({type, res * Eigen::Vector2d(0.5 * (cx.begin + cx.end), 0.5 * (cy.begin + cy.end))});
    }
  }
  return out;
}

}  // namespace placegraph::sim
