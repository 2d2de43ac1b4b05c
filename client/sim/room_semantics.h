// The semantic layer of a world: a category per room from its size and shape, and objects
// drawn per category from COCO classes, placed in free space near walls. SimulateRun calls it.
#ifndef PLACEGRAPH_CLIENT_SIM_ROOM_SEMANTICS_H_
#define PLACEGRAPH_CLIENT_SIM_ROOM_SEMANTICS_H_

#include <cstdint>
#include <vector>

#include "client/sim/room_category.h"
#include "client/sim/world.h"
#include "service/core/status.h"

namespace placegraph::sim {

struct SemanticsOptions {
  double objects_per_m2 = 0.12;       // mean object density of a room (its category scales it)
  int max_objects_per_room = 40;      // cap, so halls do not fill up
  double wall_distance_min_m = 0.2;   // objects stand at least this far from a wall ...
  double wall_distance_max_m = 0.8;   // ... and at most this far (furniture lines walls)
  double min_object_spacing_m = 0.4;  // two objects are at least this far apart
  double corridor_max_width_m = 4.0;  // a room narrower than this (RoomShape::mean_width_m) can be a corridor
  double corridor_min_aspect = 5.0;   // ... when its area is at least this many width squares
  double hall_min_area_m2 = 80.0;     // non-corridor rooms this large are halls
  double small_room_max_area_m2 = 6.0;  // rooms up to this size are storage or washrooms

  // Names the broken rule: densities and distances >= 0, wall_distance_min_m <=
  // wall_distance_max_m, max_objects_per_room >= 0, areas, width and aspect > 0.
  Status Validate() const;
};

struct RoomShape {
  double area_m2 = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double mean_width_m = 0.0;  // 4 x mean distance of its cells to its border: a strip's width, 2/3 of a square's side
  double aspect = 0.0;        // area / mean_width^2: long for corridors, rings and corridor networks
  double elongation = 1.0;    // sqrt of the ratio of the cells' principal second moments (>= 1)
};

// Size and shape of every room, index label - 1.
std::vector<RoomShape> MeasureRooms(const World& world);

struct PlacedObject {
  uint16_t class_id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  uint32_t room_label = 0;
};

struct WorldSemantics {
  std::vector<RoomCategory> categories;  // index label - 1
  std::vector<RoomShape> shapes;         // index label - 1
  std::vector<PlacedObject> objects;     // object id = index + 1, grouped by room label
};

// Rooms the generator marks as corridors are corridors, its rooms are not; an unknown room is
// one when thin and long (a ring or network too: aspect is about length / width); then size (halls, small rooms), with a seeded draw among
// the categories a room of that size can be. Same world, options and seed: same result.
WorldSemantics MakeWorldSemantics(const World& world, const SemanticsOptions& options, uint64_t seed);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_ROOM_SEMANTICS_H_
