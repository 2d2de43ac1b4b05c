// Room categories of the simulated buildings (what a person would call the room) and the
// rule that picks one from a room's size and shape. The world semantics and run files use it.
#ifndef PLACEGRAPH_CLIENT_SIM_ROOM_CATEGORY_H_
#define PLACEGRAPH_CLIENT_SIM_ROOM_CATEGORY_H_

#include <cstdint>
#include <string_view>

namespace placegraph::sim {

enum class RoomCategory : uint8_t {
  kOffice = 0,
  kMeetingRoom,
  kKitchen,
  kCorridor,
  kHall,
  kLab,
  kStorage,
  kWashroom,
};

inline constexpr int kNumRoomCategories = 8;

// "office", "meeting_room", "kitchen", "corridor", "hall", "lab", "storage", "washroom".
std::string_view RoomCategoryName(RoomCategory category);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_ROOM_CATEGORY_H_
