// Seeded generator of office-like buildings: a corridor network with every junction type,
// rooms on both sides with doors, outer walls. World building and placegraph-sim call it.
#ifndef PLACEGRAPH_CLIENT_SIM_BUILDING_GENERATOR_H_
#define PLACEGRAPH_CLIENT_SIM_BUILDING_GENERATOR_H_

#include <cstdint>
#include <vector>

#include "client/sim/occupancy_grid.h"
#include "client/sim/room_labels.h"
#include "service/core/queries.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct BuildingOptions {
  double width_m = 60.0;              // outside size along x, outer walls included
  double height_m = 40.0;             // outside size along y
  double resolution_m = 0.05;         // metres per cell
  double corridor_width_m = 2.0;      // wall centre to wall centre
  double room_depth_m = 4.5;          // one row of rooms; blocks between corridors hold two
  double min_room_width_m = 3.0;      // room width along its corridor
  double max_room_width_m = 6.0;
  double door_width_m = 1.0;
  double wall_thickness_m = 0.15;     // inner walls
  double outer_wall_thickness_m = 0.3;
  double block_jitter = 0.2;          // blocks between corridors vary in size by up to this fraction
  double interior_edge_probability = 0.6;  // chance of each corridor edge off the outer ring
  uint64_t seed = 1;                  // same seed and options: byte-identical building

  // Names the broken rule: sizes > 0, min_room_width <= max_room_width, a door fits a
  // room (door + 2 walls <= min_room_width), walls thinner than corridors, jitter in
  // [0, 0.5), probability in [0, 1], at least one cell per wall, and the building large
  // enough for 3x3 corridor lines with two inner junctions.
  Status Validate() const;
};

struct GeneratedJunction {
  core::JunctionType type = core::JunctionType::kNone;  // END, L, T or CROSS
  Eigen::Vector2d position = Eigen::Vector2d::Zero();    // centre of the junction, world metres
};

struct GeneratedBuilding {
  OccupancyGrid grid;          // free or occupied, no unknown cells; origin (0, 0)
  RoomLabelImage labels;       // free cells only; door openings belong to their room
  std::vector<Room> rooms;     // label 1 is the corridor network, then one per room
  std::vector<GeneratedJunction> junctions;  // every corridor node that is not a straight pass
};

inline constexpr uint32_t kCorridorLabel = 1;

// INVALID_ARGUMENT when the options do not validate, INTERNAL when no corridor network
// satisfying the rules was found (not seen with valid options).
Result<GeneratedBuilding> GenerateBuilding(const BuildingOptions& options);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_BUILDING_GENERATOR_H_
