#include "client/sim/category_objects.h"

#include <array>
#include <cassert>

namespace placegraph::sim {
namespace {

// COCO-80 ids used below (coco_classes.h holds the names).
constexpr uint16_t kFireHydrant = 10;  // stands in for a fire extinguisher
constexpr uint16_t kBench = 13;
constexpr uint16_t kBackpack = 24;
constexpr uint16_t kSuitcase = 28;
constexpr uint16_t kBottle = 39;
constexpr uint16_t kCup = 41;
constexpr uint16_t kBowl = 45;
constexpr uint16_t kChair = 56;
constexpr uint16_t kCouch = 57;
constexpr uint16_t kPottedPlant = 58;
constexpr uint16_t kDiningTable = 60;  // desks and tables
constexpr uint16_t kToilet = 61;
constexpr uint16_t kTv = 62;  // monitors
constexpr uint16_t kLaptop = 63;
constexpr uint16_t kMouse = 64;
constexpr uint16_t kKeyboard = 66;
constexpr uint16_t kMicrowave = 68;
constexpr uint16_t kOven = 69;
constexpr uint16_t kToaster = 70;
constexpr uint16_t kSink = 71;
constexpr uint16_t kRefrigerator = 72;
constexpr uint16_t kBook = 73;
constexpr uint16_t kClock = 74;
constexpr uint16_t kVase = 75;
constexpr uint16_t kScissors = 76;
constexpr uint16_t kHairDrier = 78;
constexpr uint16_t kToothbrush = 79;

// Indexed by RoomCategory.
const std::array<CategoryObjects, kNumRoomCategories>& Table() {
  static const std::array<CategoryObjects, kNumRoomCategories> table = {{
      // office: desks with monitors, keyboards and laptops, chairs
      {1.0, 2, {{kChair, 4}, {kDiningTable, 2}, {kTv, 2}, {kLaptop, 2}, {kKeyboard, 2}, {kMouse, 1},
                {kBook, 1}, {kPottedPlant, 0.5}, {kCup, 0.5}, {kClock, 0.3}}},
      // meeting room: many chairs around a table, a screen
      {1.2, 3, {{kChair, 6}, {kDiningTable, 2}, {kTv, 1}, {kLaptop, 1}, {kCup, 1}, {kBottle, 0.5},
                {kClock, 0.3}, {kPottedPlant, 0.5}}},
      // kitchen
      {1.5, 3, {{kRefrigerator, 2}, {kMicrowave, 2}, {kSink, 2}, {kCup, 3}, {kOven, 1}, {kToaster, 0.5},
                {kBottle, 1}, {kBowl, 1}, {kDiningTable, 1}, {kChair, 1.5}}},
      // corridor: few objects, mostly along the walls
      {0.15, 0, {{kPottedPlant, 2}, {kBench, 1}, {kFireHydrant, 1.5}, {kClock, 0.3}, {kChair, 0.3}}},
      // hall
      {0.5, 2, {{kCouch, 2}, {kChair, 3}, {kPottedPlant, 2}, {kBench, 1}, {kTv, 0.5}, {kDiningTable, 1}}},
      // lab: benches (tables), screens, tools
      {1.0, 2, {{kDiningTable, 3}, {kChair, 3}, {kTv, 2}, {kLaptop, 2}, {kKeyboard, 1.5}, {kMouse, 1},
                {kBottle, 1}, {kScissors, 0.5}, {kBook, 1}}},
      // storage
      {1.0, 1, {{kSuitcase, 2}, {kBook, 2}, {kBackpack, 1}, {kBottle, 1}, {kVase, 0.5}, {kChair, 0.5}}},
      // washroom
      {1.0, 1, {{kToilet, 3}, {kSink, 3}, {kToothbrush, 0.5}, {kHairDrier, 0.5}, {kBottle, 0.5}}},
  }};
  return table;
}

}  // namespace

const CategoryObjects& ObjectsFor(RoomCategory category) {
  const size_t i = static_cast<size_t>(category);
  assert(i < Table().size());
  return Table()[i];
}

}  // namespace placegraph::sim
