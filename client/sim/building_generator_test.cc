#include "client/sim/building_generator.h"

#include <set>

#include <gtest/gtest.h>

#include "client/sim/sim_test_data.h"

namespace placegraph::sim {
namespace {

TEST(GenerateBuilding, SameSeedGivesIdenticalGridAndLabels) {
  const auto a = GenerateBuilding(testing::SmallBuildingOptions(7));
  const auto b = GenerateBuilding(testing::SmallBuildingOptions(7));
  ASSERT_TRUE(a.ok()) << a.status().ToString();
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a->grid.cells(), b->grid.cells());
  EXPECT_EQ(a->labels.labels(), b->labels.labels());
  EXPECT_EQ(a->rooms.size(), b->rooms.size());
}

uint64_t Fnv1a(const void* data, size_t size, uint64_t hash = 14695981039346656037ULL) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ULL;
  return hash;
}

// The generator promises the same bytes on every platform and compiler. This pins the
// output for one seed: an intended change to the generator updates the number here.
TEST(GenerateBuilding, OutputIsPinnedForSeedOne) {
  const auto b = GenerateBuilding(testing::SmallBuildingOptions(1));
  ASSERT_TRUE(b.ok());
  uint64_t hash = Fnv1a(b->grid.cells().data(), b->grid.cells().size());
  for (const uint32_t label : b->labels.labels()) {
    const uint8_t little_endian[4] = {static_cast<uint8_t>(label), static_cast<uint8_t>(label >> 8),
                                      static_cast<uint8_t>(label >> 16), static_cast<uint8_t>(label >> 24)};
    hash = Fnv1a(little_endian, 4, hash);
  }
  EXPECT_EQ(hash, 5745109464354531696ULL) << "grid + labels hash changed";
}

TEST(GenerateBuilding, DifferentSeedGivesADifferentBuilding) {
  const auto a = GenerateBuilding(testing::SmallBuildingOptions(7));
  const auto b = GenerateBuilding(testing::SmallBuildingOptions(8));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(a->grid.cells(), b->grid.cells());
}

// Corridor outlets of a junction: the four directions in which the cell one corridor
// width from its centre is still corridor.
std::vector<Eigen::Vector2d> Outlets(const GeneratedBuilding& b, const Eigen::Vector2d& centre, double corridor_m) {
  std::vector<Eigen::Vector2d> outlets;
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(1, 0), Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1),
                                  Eigen::Vector2d(0, -1)}) {
    const CellIndex c = b.grid.WorldToCell(centre + corridor_m * d);
    if (b.grid.IsFree(c) && b.labels.LabelAt(c) == kCorridorLabel) outlets.push_back(d);
  }
  return outlets;
}

TEST(GenerateBuilding, HasEveryJunctionTypeAndTheGridAgrees) {
  for (const uint64_t seed : {1, 2, 3, 4, 5}) {
    const BuildingOptions options = testing::SmallBuildingOptions(seed);
    const auto b = GenerateBuilding(options);
    ASSERT_TRUE(b.ok()) << b.status().ToString();
    std::set<core::JunctionType> types;
    for (const GeneratedJunction& j : b->junctions) {
      types.insert(j.type);
      ASSERT_EQ(b->labels.LabelAt(j.position), kCorridorLabel) << "seed " << seed;
      const auto outlets = Outlets(*b, j.position, options.corridor_width_m);
      switch (j.type) {
        case core::JunctionType::kEnd:
          EXPECT_EQ(outlets.size(), 1u) << "seed " << seed;
          break;
        case core::JunctionType::kL:
          ASSERT_EQ(outlets.size(), 2u) << "seed " << seed;
          EXPECT_EQ(outlets[0].dot(outlets[1]), 0.0) << "L outlets must be perpendicular, seed " << seed;
          break;
        case core::JunctionType::kT:
          EXPECT_EQ(outlets.size(), 3u) << "seed " << seed;
          break;
        case core::JunctionType::kCross:
          EXPECT_EQ(outlets.size(), 4u) << "seed " << seed;
          break;
        case core::JunctionType::kNone:
          ADD_FAILURE() << "a straight corridor is not a junction";
      }
    }
    EXPECT_EQ(types, (std::set<core::JunctionType>{core::JunctionType::kEnd, core::JunctionType::kL,
                                                   core::JunctionType::kT, core::JunctionType::kCross}))
        << "seed " << seed;
  }
}

TEST(GenerateBuilding, EveryRoomIsReachableFromTheCorridorThroughItsDoor) {
  const auto b = GenerateBuilding(testing::SmallBuildingOptions(3));
  ASSERT_TRUE(b.ok());
  const GridGeometry& g = b->grid.geometry();
  size_t seed = 0;
  while (b->labels.labels()[seed] != kCorridorLabel) ++seed;
  std::vector<uint8_t> seen(g.num_cells(), 0);
  std::vector<size_t> stack{seed};
  seen[seed] = 1;
  std::set<uint32_t> reached;
  while (!stack.empty()) {
    const CellIndex c = g.CellAt(stack.back());
    stack.pop_back();
    reached.insert(b->labels.LabelAt(c));
    for (const CellIndex n : FourNeighbours(c)) {
      if (b->grid.IsFree(n) && !seen[g.Index(n)]) {
        seen[g.Index(n)] = 1;
        stack.push_back(g.Index(n));
      }
    }
  }
  EXPECT_EQ(reached.size(), b->rooms.size());
  EXPECT_GT(b->rooms.size(), 30u);
  // Walls and outer walls: the border of the grid is never free.
  for (int x = 0; x < g.width; ++x) EXPECT_FALSE(b->grid.IsFree({x, 0}));
}

TEST(GenerateBuilding, OnlyFreeCellsCarryLabels) {
  const auto b = GenerateBuilding(testing::SmallBuildingOptions(4));
  ASSERT_TRUE(b.ok());
  for (size_t i = 0; i < b->grid.cells().size(); ++i) {
    ASSERT_EQ(b->grid.cells()[i] == CellState::kFree, b->labels.labels()[i] != 0) << "cell " << i;
  }
  EXPECT_EQ(b->rooms.front().kind, RoomKind::kCorridor);
  EXPECT_EQ(b->labels.max_label(), b->rooms.size());
}

TEST(BuildingOptions, ValidateNamesTheBrokenRule) {
  BuildingOptions tiny = testing::SmallBuildingOptions(1);
  tiny.width_m = 25.0;
  const Status small = tiny.Validate();
  EXPECT_FALSE(small.ok());
  EXPECT_NE(small.message().find("corridor lines"), std::string::npos);
  EXPECT_FALSE(GenerateBuilding(tiny).ok());

  BuildingOptions wide_door = testing::SmallBuildingOptions(1);
  wide_door.door_width_m = 3.5;
  EXPECT_NE(wide_door.Validate().message().find("door_width_m"), std::string::npos);

  BuildingOptions rooms = testing::SmallBuildingOptions(1);
  rooms.max_room_width_m = 2.0;
  EXPECT_NE(rooms.Validate().message().find("max_room_width_m"), std::string::npos);
  EXPECT_TRUE(testing::SmallBuildingOptions(1).Validate().ok());
}

}  // namespace
}  // namespace placegraph::sim
