#include "client/sim/room_semantics.h"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "client/sim/category_objects.h"
#include "client/sim/coco_classes.h"
#include "client/sim/sim_test_data.h"
#include "client/sim/wall_distance.h"

namespace placegraph::sim {
namespace {

const World& SmallWorld() { return testing::SmallWorld(3); }

TEST(CocoClasses, StandardOrderIdsOfTheClassesTheRoomsUse) {
  EXPECT_EQ(kCocoClassNames.size(), 80u);
  EXPECT_EQ(CocoClassId("person"), 0);
  EXPECT_EQ(CocoClassId("fire hydrant"), 10);
  EXPECT_EQ(CocoClassId("bench"), 13);
  EXPECT_EQ(CocoClassId("cup"), 41);
  EXPECT_EQ(CocoClassId("chair"), 56);
  EXPECT_EQ(CocoClassId("potted plant"), 58);
  EXPECT_EQ(CocoClassId("dining table"), 60);
  EXPECT_EQ(CocoClassId("tv"), 62);
  EXPECT_EQ(CocoClassId("laptop"), 63);
  EXPECT_EQ(CocoClassId("keyboard"), 66);
  EXPECT_EQ(CocoClassId("microwave"), 68);
  EXPECT_EQ(CocoClassId("sink"), 71);
  EXPECT_EQ(CocoClassId("refrigerator"), 72);
  EXPECT_EQ(CocoClassId("toothbrush"), 79);
  EXPECT_FALSE(CocoClassId("desk"));
}

TEST(CategoryObjects, KitchensHoldKitchenThingsAndCorridorsFewThings) {
  std::set<std::string_view> kitchen;
  for (const WeightedClass& c : ObjectsFor(RoomCategory::kKitchen).classes) kitchen.insert(kCocoClassNames[c.class_id]);
  for (const char* name : {"refrigerator", "microwave", "sink", "cup"}) EXPECT_TRUE(kitchen.count(name)) << name;
  std::set<std::string_view> office;
  for (const WeightedClass& c : ObjectsFor(RoomCategory::kOffice).classes) office.insert(kCocoClassNames[c.class_id]);
  for (const char* name : {"chair", "dining table", "tv", "laptop", "keyboard"}) EXPECT_TRUE(office.count(name)) << name;
  EXPECT_LT(ObjectsFor(RoomCategory::kCorridor).density_scale, ObjectsFor(RoomCategory::kOffice).density_scale);
}

TEST(MakeWorldSemantics, GeneratedCorridorIsACorridorAndRoomsAreNot) {
  const WorldSemantics s = MakeWorldSemantics(SmallWorld(), SemanticsOptions{}, 1);
  ASSERT_EQ(s.categories.size(), SmallWorld().rooms.size());
  EXPECT_EQ(s.categories[kCorridorLabel - 1], RoomCategory::kCorridor);
  EXPECT_EQ(std::count(s.categories.begin(), s.categories.end(), RoomCategory::kCorridor), 1);
  // Generated rooms are 3-6 m by 4.5 m: mostly offices, never halls.
  EXPECT_GT(std::count(s.categories.begin(), s.categories.end(), RoomCategory::kOffice),
            static_cast<long>(s.categories.size() / 3));
  EXPECT_EQ(std::count(s.categories.begin(), s.categories.end(), RoomCategory::kHall), 0);
}

TEST(MakeWorldSemantics, ObjectsStandInTheirRoomNearAWallApartAndOfTheirCategory) {
  const World& world = SmallWorld();
  const SemanticsOptions options;
  const WorldSemantics s = MakeWorldSemantics(world, options, 1);
  const std::vector<float> wall = WallDistance(world.grid);
  ASSERT_GT(s.objects.size(), world.rooms.size());
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const PlacedObject& o = s.objects[i];
    const CellIndex c = world.grid.WorldToCell(o.position);
    ASSERT_TRUE(world.grid.IsFree(c));
    EXPECT_EQ(world.labels.LabelAt(c), o.room_label);
    const float d = wall[world.grid.geometry().Index(c)];
    EXPECT_GE(d, options.wall_distance_min_m - 1e-6);
    EXPECT_LE(d, options.wall_distance_max_m + 1e-6);
    const auto& classes = ObjectsFor(s.categories[o.room_label - 1]).classes;
    EXPECT_TRUE(std::any_of(classes.begin(), classes.end(), [&](const WeightedClass& w) { return w.class_id == o.class_id; }));
    for (size_t j = 0; j < i; ++j) {
      if (s.objects[j].room_label == o.room_label) {
        EXPECT_GE((s.objects[j].position - o.position).norm(), options.min_object_spacing_m - 1e-9);
      }
    }
  }
}

TEST(MakeWorldSemantics, SameSeedSameSemanticsOtherSeedOtherObjects) {
  const WorldSemantics a = MakeWorldSemantics(SmallWorld(), SemanticsOptions{}, 7);
  const WorldSemantics b = MakeWorldSemantics(SmallWorld(), SemanticsOptions{}, 7);
  const WorldSemantics c = MakeWorldSemantics(SmallWorld(), SemanticsOptions{}, 8);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].class_id, b.objects[i].class_id);
    EXPECT_EQ(a.objects[i].position, b.objects[i].position);
  }
  EXPECT_EQ(a.categories, b.categories);
  const bool same = a.objects.size() == c.objects.size() &&
                    std::equal(a.objects.begin(), a.objects.end(), c.objects.begin(),
                               [](const PlacedObject& x, const PlacedObject& y) { return x.position == y.position; });
  EXPECT_FALSE(same);
}

TEST(MakeWorldSemantics, EveryRealPlanHasACorridorAndRoomsOfSeveralKinds) {
  const auto dir = testing::FloorPlanDir();
  if (!dir) GTEST_SKIP() << "floor plans not found";
  for (const char* name : {"office_a", "office_h", "lab_intel", "Freiburg52_scan"}) {
    const auto image = *dir / (std::string(name) + ".png");
    auto world = LoadFloorPlanWorld(image, LandmarkOptions{}, GroundTruthPathFor(image));
    ASSERT_TRUE(world.ok()) << world.status().ToString();
    const WorldSemantics s = MakeWorldSemantics(*world, SemanticsOptions{}, 1);
    EXPECT_GE(std::count(s.categories.begin(), s.categories.end(), RoomCategory::kCorridor), 1) << name;
    EXPECT_GE(std::set<RoomCategory>(s.categories.begin(), s.categories.end()).size(), 3u) << name;
  }
}

TEST(SemanticsOptions, ValidateNamesTheBrokenRule) {
  SemanticsOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.wall_distance_min_m = 1.0;
  o.wall_distance_max_m = 0.5;
  EXPECT_NE(o.Validate().message().find("wall_distance_max_m"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::sim
