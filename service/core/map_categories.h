// A map's place categories: the list robots' classifier vectors follow, in their order, and the
// prior π(c) of each. Set when the map is created (placegraph map create --categories).
#ifndef PLACEGRAPH_SERVICE_CORE_MAP_CATEGORIES_H_
#define PLACEGRAPH_SERVICE_CORE_MAP_CATEGORIES_H_

#include <cstddef>
#include <string>
#include <vector>

namespace placegraph::core {

inline constexpr size_t kMaxCategories = 64;  // names of a map, entries of a vector (IDL bound)

// The list of a map that names none, in the order its vectors follow.
inline std::vector<std::string> DefaultPlaceCategories() {
  return {"office", "corridor", "kitchen", "meeting_room", "lab", "hall", "washroom", "storage"};
}

struct MapCategories {
  std::vector<std::string> names;  // empty: the default list (DefaultPlaceCategories)
  std::vector<double> prior;       // empty: uniform; else one > 0 per name
  bool operator==(const MapCategories&) const = default;
};

}  // namespace placegraph::core

#endif  // PLACEGRAPH_SERVICE_CORE_MAP_CATEGORIES_H_
