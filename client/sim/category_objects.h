// Which COCO objects each room category holds and how densely: the per-category object
// distribution the world semantics draw from. Kept in one table so it reads like a survey.
#ifndef PLACEGRAPH_CLIENT_SIM_CATEGORY_OBJECTS_H_
#define PLACEGRAPH_CLIENT_SIM_CATEGORY_OBJECTS_H_

#include <cstdint>
#include <vector>

#include "client/sim/room_category.h"

namespace placegraph::sim {

struct WeightedClass {
  uint16_t class_id = 0;  // COCO-80 id
  double weight = 0.0;    // relative frequency within the category (> 0)
};

struct CategoryObjects {
  double density_scale = 1.0;          // times SemanticsOptions::objects_per_m2
  int min_objects = 0;                 // a room of this category holds at least this many
  std::vector<WeightedClass> classes;  // never empty
};

// The distribution of one category (a static table; the reference stays valid).
const CategoryObjects& ObjectsFor(RoomCategory category);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_CATEGORY_OBJECTS_H_
