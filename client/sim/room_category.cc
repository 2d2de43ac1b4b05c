#include "client/sim/room_category.h"

namespace placegraph::sim {

std::string_view RoomCategoryName(RoomCategory category) {
  switch (category) {
    case RoomCategory::kOffice: return "office";
    case RoomCategory::kMeetingRoom: return "meeting_room";
    case RoomCategory::kKitchen: return "kitchen";
    case RoomCategory::kCorridor: return "corridor";
    case RoomCategory::kHall: return "hall";
    case RoomCategory::kLab: return "lab";
    case RoomCategory::kStorage: return "storage";
    case RoomCategory::kWashroom: return "washroom";
  }
  return "unknown";
}

}  // namespace placegraph::sim
