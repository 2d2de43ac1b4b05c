#include "service/mapping/place_category_guesser.h"

#include <gtest/gtest.h>

#include "service/core/coco_classes.h"

namespace placegraph::mapping {
namespace {

core::Place PlaceWith(std::initializer_list<std::pair<const char*, uint32_t>> objects, double length = 4.0,
                      double width = 3.0) {
  core::Place p;
  for (const auto& [name, count] : objects) {
    p.object_counts[*core::CocoClassId(name)] = count;
    p.object_sightings[*core::CocoClassId(name)] = 3;  // seen from several keyframes
  }
  p.extent.extend(Eigen::Vector2d(0.0, 0.0));
  p.extent.extend(Eigen::Vector2d(length, width));
  return p;
}

TEST(PlaceCategoryGuesser, NamesRoomsByTheirTellingObjects) {
  PlaceCategoryGuesser g;
  EXPECT_EQ(g.Guess(PlaceWith({{"refrigerator", 1}, {"cup", 3}, {"chair", 2}})), "kitchen");
  EXPECT_EQ(g.Guess(PlaceWith({{"toilet", 2}, {"sink", 2}})), "washroom");
  EXPECT_EQ(g.Guess(PlaceWith({{"keyboard", 2}, {"mouse", 1}, {"chair", 3}, {"dining table", 2}})), "office");
  EXPECT_EQ(g.Guess(PlaceWith({{"chair", 8}, {"dining table", 1}, {"tv", 1}})), "meeting_room");
  EXPECT_EQ(g.Guess(PlaceWith({{"couch", 2}, {"potted plant", 1}})), "hall");
  EXPECT_EQ(g.Guess(PlaceWith({{"suitcase", 1}, {"book", 2}})), "storage");
}

TEST(PlaceCategoryGuesser, ALongNarrowPlaceIsACorridorUnlessItsObjectsSayOtherwise) {
  PlaceCategoryGuesser g;
  EXPECT_EQ(g.Guess(PlaceWith({}, 20.0, 1.0)), "corridor");
  EXPECT_EQ(g.Guess(PlaceWith({{"potted plant", 1}}, 12.0, 2.0)), "corridor");
  EXPECT_EQ(g.Guess(PlaceWith({{"refrigerator", 1}, {"microwave", 1}}, 12.0, 2.0)), "kitchen");
  EXPECT_EQ(g.Guess(PlaceWith({}, 6.0, 1.0)), "") << "too short for a corridor, no objects";
  EXPECT_EQ(g.Guess(PlaceWith({{"cup", 2}, {"bowl", 1}}, 20.0, 12.0)), "corridor") << "a network spans 20 m";
}

TEST(PlaceCategoryGuesser, ANetworkIsACorridorWhateverItSawThroughItsDoorsUnlessItIsAHall) {
  PlaceCategoryGuesser g;
  // 50 m x 29 m, as a generated building's corridors: a kitchen's evidence seen through doors.
  EXPECT_EQ(g.Guess(PlaceWith({{"refrigerator", 2}, {"microwave", 1}, {"cup", 3}}, 50.0, 29.0)), "corridor");
  EXPECT_EQ(g.Guess(PlaceWith({{"refrigerator", 2}, {"microwave", 1}, {"cup", 3}}, 10.0, 8.0)), "kitchen")
      << "a room-sized place keeps its objects' verdict";
  EXPECT_EQ(g.Guess(PlaceWith({{"couch", 3}, {"bench", 2}}, 24.0, 18.0)), "hall") << "a big lobby";
}

TEST(PlaceCategoryGuesser, TooLittleEvidenceIsNoGuess) {
  PlaceCategoryGuesser g;
  EXPECT_EQ(g.Guess(core::Place{}), "");
  EXPECT_EQ(g.Guess(PlaceWith({{"chair", 1}})), "") << "one chair is no meeting room";
}

TEST(PlaceCategoryGuesser, MinCueClassesAsksForSeveralKindsOfEvidence) {
  EXPECT_EQ(PlaceCategoryGuesser().Guess(PlaceWith({{"refrigerator", 1}})), "kitchen");
  PlaceCategoryOptions o;
  o.min_cue_classes = 2;
  EXPECT_EQ(PlaceCategoryGuesser(o).Guess(PlaceWith({{"refrigerator", 1}})), "");
  EXPECT_EQ(PlaceCategoryGuesser(o).Guess(PlaceWith({{"refrigerator", 1}, {"sink", 1}})), "kitchen");
}

TEST(PlaceCategoryGuesser, AClassOnlyOneKeyframeSawIsNoCue) {
  PlaceCategoryGuesser g;
  core::Place p = PlaceWith({{"toilet", 1}, {"sink", 1}});
  EXPECT_EQ(g.Guess(p), "washroom");
  p.object_sightings[*core::CocoClassId("toilet")] = 1;  // a false detection, say
  EXPECT_EQ(g.Guess(p), "");
}

TEST(PlaceCategoryGuesser, ManyOfOneClassCountOnlyUpToTheCap) {
  PlaceCategoryGuesser g;
  // Twenty chairs weigh no more than three: a washroom's toilet and sink still win.
  EXPECT_EQ(g.Guess(PlaceWith({{"chair", 20}, {"toilet", 1}, {"sink", 1}})), "washroom");
}

TEST(PlaceCategoryOptions, ValidateNamesTheBrokenRule) {
  PlaceCategoryOptions o;
  EXPECT_TRUE(o.Validate().ok());
  o.count_cap = 0;
  EXPECT_NE(o.Validate().message().find("count_cap"), std::string::npos);
  o = {};
  o.corridor_min_elongation = 0.5;
  EXPECT_NE(o.Validate().message().find("corridor_min_elongation"), std::string::npos);
}

}  // namespace
}  // namespace placegraph::mapping
