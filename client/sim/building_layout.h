// Rooms and corridors of a generated building as rectangles in cells, laid out from its
// corridor lattice. building_generator.cc paints the result into a grid.
#ifndef PLACEGRAPH_CLIENT_SIM_BUILDING_LAYOUT_H_
#define PLACEGRAPH_CLIENT_SIM_BUILDING_LAYOUT_H_

#include <vector>

#include "client/sim/corridor_lattice.h"
#include "client/sim/rng.h"

namespace placegraph::sim {

// Cells [x0, x1) x [y0, y1).
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool Contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

enum class Side : uint8_t { kBottom, kTop, kLeft, kRight };

struct PlannedRoom {
  Rect rect;
  Side door_side = Side::kTop;  // the side facing its corridor
  Span door;                    // cells along that side (x for top/bottom, y for left/right); empty: no door
};

struct BuildingLayout {
  Rect interior;                 // inside the outer walls
  std::vector<Rect> corridors;   // junction tiles and the edges between them
  std::vector<PlannedRoom> rooms;
};

struct LayoutParams {
  int min_room_cells = 60;  // room width along its corridor
  int max_room_cells = 120;
  int door_cells = 20;
  int wall_cells = 3;       // doors keep this plus one cell away from side walls
};

// Every block between corridors becomes one or two strips of rooms facing the corridors
// on its sides (deep rooms where only one side has a corridor); rooms along the outer
// walls face the ring. Each room has a door onto its corridor where space allows.
BuildingLayout LayOutRooms(const CorridorLattice& lattice, const Rect& interior, const LayoutParams& params, Rng& rng);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_BUILDING_LAYOUT_H_
