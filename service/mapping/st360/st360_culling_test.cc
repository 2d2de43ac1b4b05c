// The segmenter's culling steps and ablation switches end to end, on constructed walks.
#include <algorithm>
#include <numbers>

#include <gtest/gtest.h>

#include "service/mapping/st360/st360_segmenter.h"
#include "service/mapping/st360/test_keyframes.h"
#include "service/mapping/st360/test_scans.h"

namespace placegraph::mapping::st360 {
namespace {

using testing::Dets;
using testing::Kf;
using testing::Walls;
using Kind = core::PlaceChange::Kind;

size_t LivePlaces(const PlaceSegmenterInterface& s) {
  return std::count_if(s.places().begin(), s.places().end(), [](const auto& p) { return p.second.merged_into == 0; });
}

// Decisions at once; no place matching, local consistency nor global merge, so each robot keeps
// its own twins.
St360Options Twins(St360Options o = {}) {
  o.change.max_detection_wait_keyframes = 0;
  o.place_match.enabled = false;
  o.local_consistency.enabled = false;
  o.global_merge.enabled = false;
  return o;
}

void WalkTwoRooms(St360Segmenter& s, const std::string& robot) {
  for (uint64_t i = 0; i < 12; ++i) s.AddKeyframe(Kf(robot, i + 1, 0.5 * i, 0.0, i < 6 ? Walls(1, 20) : Walls(101, 20)));
}

core::LoopClosure Closure(const std::string& robot, uint64_t id, const std::string& matched_robot, uint64_t matched) {
  return {"test", robot, id, matched_robot, matched, {}, 0.9f};
}

TEST(LoopClosureMerge, MergesTwinPlacesAndMigratesTheirEdges) {
  St360Segmenter s(Twins());
  WalkTwoRooms(s, "a");
  WalkTwoRooms(s, "b");
  ASSERT_EQ(LivePlaces(s), 4u);
  ASSERT_EQ(s.edges().size(), 2u);
  const uint64_t a1 = *s.PlaceOf({"a", 1}), b1 = *s.PlaceOf({"a", 12});
  const uint64_t a2 = *s.PlaceOf({"b", 1}), b2 = *s.PlaceOf({"b", 12});

  const auto changes = s.AddLoopClosure(Closure("b", 10, "a", 10));
  EXPECT_EQ(s.places().at(b2).merged_into, b1) << "the current keyframe's place joins the matched one's";
  EXPECT_EQ(*s.PlaceOf({"b", 12}), b1);
  EXPECT_TRUE(std::any_of(changes.begin(), changes.end(), [&](const core::PlaceChange& c) {
    return c.kind == Kind::kPlaceMerged && c.id == b2 && c.merged_into == b1;
  }));
  s.AddLoopClosure(Closure("b", 2, "a", 2));
  EXPECT_EQ(*s.PlaceOf({"b", 1}), a1);
  EXPECT_EQ(LivePlaces(s), 2u);
  ASSERT_EQ(s.edges().size(), 1u) << "a2-b1 became a twin of a1-b1";
  const core::PlaceEdge& e = s.edges().begin()->second;
  EXPECT_EQ(std::minmax(e.from, e.to), std::minmax(a1, b1));
  EXPECT_EQ(e.traversals, 2u);
  EXPECT_EQ(s.places().at(a2).merged_into, a1);
}

TEST(LoopClosureMerge, ClosuresBetweenUnlikeKeyframesMergeOnlyWhenAllowed) {
  for (double max_p : {0.2, 1.0}) {
    St360Options o = Twins();
    o.loop_closure.max_p_change = max_p;
    St360Segmenter s(o);
    WalkTwoRooms(s, "a");
    s.AddLoopClosure(Closure("a", 12, "a", 1));  // room B against room A: no landmark in common
    EXPECT_EQ(LivePlaces(s), max_p < 1.0 ? 2u : 1u);
  }
}

TEST(LoopClosureMerge, WaitsUntilBothKeyframesAreDecided) {
  St360Options o = Twins();
  o.change.max_detection_wait_keyframes = 5;
  St360Segmenter s(o);
  WalkTwoRooms(s, "a");
  s.Flush();
  for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("b", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  ASSERT_FALSE(s.PlaceOf({"b", 2})) << "still waiting for detections";
  s.AddLoopClosure(Closure("b", 2, "a", 2));
  for (uint64_t i = 1; i <= 6; ++i) s.AddDetections(Dets("b", i, {}));
  EXPECT_EQ(*s.PlaceOf({"b", 2}), *s.PlaceOf({"a", 2}));
}

TEST(LoopClosureMerge, OffWithoutMerging) {
  St360Segmenter s(WithAblation(Twins(), Ablation::kNoMerging));
  WalkTwoRooms(s, "a");
  WalkTwoRooms(s, "b");
  s.AddLoopClosure(Closure("b", 10, "a", 10));
  EXPECT_EQ(LivePlaces(s), 4u);
}

// Robot "a" walks from room 1 (x < 2.75) through a 0.9 m door into room 2 and back, a scan with
// every keyframe; `scans` false sends none.
void WalkThroughDoorAndBack(St360Segmenter& s, bool scans) {
  const auto walls = testing::WallWithDoor(2.75, 0.9);
  for (uint64_t i = 0; i < 24; ++i) {
    const bool back = i >= 12;
    const double x = 0.5 * (back ? 23 - i : i);
    if (scans) s.AddScan(testing::RaycastScan("a", i + 1, x, 0.0, back ? std::numbers::pi : 0.0, walls));
    s.AddKeyframe(Kf("a", i + 1, x, 0.0, x < 2.75 ? Walls(1, 20) : Walls(101, 20)));
  }
}

TEST(DoorwayMerge, PlacesADoorwaySeparatesStayApartUnderALoopClosure) {
  for (const bool scans : {true, false}) {
    St360Options o = Twins();
    o.place_match.enabled = true;      // the walk back joins room 1 again
    o.loop_closure.max_p_change = 1.0;  // the paper: every closure merges
    St360Segmenter s(o);
    WalkThroughDoorAndBack(s, scans);
    const uint64_t room1 = *s.PlaceOf({"a", 1}), room2 = *s.PlaceOf({"a", 12});
    ASSERT_NE(room1, room2);
    ASSERT_EQ(*s.PlaceOf({"a", 24}), room1) << "came back into room 1";
    s.AddLoopClosure(Closure("a", 12, "a", 5));
    if (scans) {
      EXPECT_NE(*s.PlaceOf({"a", 12}), *s.PlaceOf({"a", 5})) << "crossed the doorway twice: two rooms";
    } else {
      EXPECT_EQ(*s.PlaceOf({"a", 12}), *s.PlaceOf({"a", 5})) << "without scans the closure merges";
    }
  }
}

// Robot "a" walks once from room 1 (x < 2.75) through a 0.9 m door into room 2, a scan with every
// keyframe. With `sliver`, the keyframe just before the door sees something else again: the change
// test opens a place there, as it does a step off a real door.
void WalkThroughDoor(St360Segmenter& s, bool sliver) {
  const auto walls = testing::WallWithDoor(2.75, 0.9);
  for (uint64_t i = 0; i < 12; ++i) {
    const double x = 0.5 * i;
    s.AddScan(testing::RaycastScan("a", i + 1, x, 0.0, 0.0, walls));
    const auto seen = sliver && i == 5 ? Walls(201, 20) : x < 2.75 ? Walls(1, 20) : Walls(101, 20);
    s.AddKeyframe(Kf("a", i + 1, x, 0.0, seen));
  }
}

St360Options AllClosuresMerge() {
  St360Options o = Twins();
  o.loop_closure.max_p_change = 1.0;  // the paper: every closure merges, unless a doorway separates
  return o;
}

TEST(DoorwayMerge, OnePassageSeparatesTheRoomsEitherSide) {
  St360Segmenter s(AllClosuresMerge());
  WalkThroughDoor(s, /*sliver=*/false);
  ASSERT_NE(*s.PlaceOf({"a", 2}), *s.PlaceOf({"a", 12}));
  s.AddLoopClosure(Closure("a", 12, "a", 2));
  EXPECT_NE(*s.PlaceOf({"a", 2}), *s.PlaceOf({"a", 12})) << "walked through the doorway once: two rooms";
}

TEST(DoorwayMerge, ASliverAtTheDoorIsSeparatedFromNeitherSide) {
  St360Segmenter s(AllClosuresMerge());
  WalkThroughDoor(s, /*sliver=*/true);
  const uint64_t room1 = *s.PlaceOf({"a", 2}), sliver = *s.PlaceOf({"a", 6}), room2 = *s.PlaceOf({"a", 12});
  ASSERT_NE(sliver, room1);
  ASSERT_NE(sliver, room2);
  // The passage runs from where the robot was before the sliver to where it is past the door.
  s.AddLoopClosure(Closure("a", 6, "a", 10));
  EXPECT_EQ(*s.PlaceOf({"a", 6}), room2) << "the sliver and the room beyond are not separated";
  s.AddLoopClosure(Closure("a", 12, "a", 2));
  EXPECT_NE(*s.PlaceOf({"a", 2}), *s.PlaceOf({"a", 12})) << "the rooms either side are";
}

// Robot "a" walks through a 0.9 m door at x = 2.75 and back out by it, seeing the same landmarks
// on both sides, so the change test never fires; returns every change the segmenter reported.
std::vector<core::PlaceChange> LookThroughDoorUnseen(St360Segmenter& s) {
  const auto walls = testing::WallWithDoor(2.75, 0.9);
  std::vector<core::PlaceChange> changes;
  for (uint64_t i = 0; i < 20; ++i) {
    const bool back = i >= 10;
    const double x = 0.5 * (back ? 19 - i : i);
    s.AddScan(testing::RaycastScan("a", i + 1, x, 0.0, back ? std::numbers::pi : 0.0, walls));
    for (auto& c : s.AddKeyframe(Kf("a", i + 1, x, 0.0, Walls(1, 20)))) changes.push_back(c);
  }
  return changes;
}

TEST(DoorwayExcursion, InAndOutByOneDoorMakesTheKeyframesBeyondItAPlace) {
  St360Segmenter s(AllClosuresMerge());
  const auto changes = LookThroughDoorUnseen(s);
  const uint64_t outside = *s.PlaceOf({"a", 1}), room = *s.PlaceOf({"a", 8});
  EXPECT_NE(room, outside);
  for (uint64_t id = 7; id <= 14; ++id) EXPECT_EQ(*s.PlaceOf({"a", id}), room) << "keyframe " << id << " stood beyond the door";
  EXPECT_EQ(*s.PlaceOf({"a", 6}), outside);
  EXPECT_EQ(*s.PlaceOf({"a", 20}), outside) << "back out";
  EXPECT_EQ(s.places().at(room).keyframes.size(), 8u);
  EXPECT_TRUE(std::any_of(changes.begin(), changes.end(), [&](const core::PlaceChange& c) {
    return c.kind == Kind::kKeyframeAssigned && c.id == room && c.keyframe == core::KeyframeRef{"a", 10};
  })) << "the daemon hears which keyframes moved";
  ASSERT_EQ(s.edges().size(), 1u);
  EXPECT_EQ(s.edges().begin()->second.traversals, 2u) << "walked in and out";
  s.AddLoopClosure(Closure("a", 10, "a", 2));
  EXPECT_NE(*s.PlaceOf({"a", 10}), *s.PlaceOf({"a", 2})) << "the doorway separates them";
}

// Robot "b" maps room 2 (x > 2.75); robot "a" then comes from room 1, joins b's place a few steps
// before the 0.9 m door (it already sees room 2's landmarks through it), walks in and back out.
TEST(DoorwayExcursion, ARoomEnteredFromItsOwnPlaceIsNotSplitAgain) {
  St360Options o = AllClosuresMerge();
  o.place_match.enabled = true;
  St360Segmenter s(o);
  for (uint64_t i = 0; i < 8; ++i) s.AddKeyframe(Kf("b", i + 1, 3.0 + 0.5 * i, 0.0, Walls(101, 20)));
  const auto walls = testing::WallWithDoor(2.75, 0.9);
  for (uint64_t i = 0; i < 21; ++i) {
    const bool back = i >= 11;
    const double x = 0.5 * (back ? 20 - i : i);
    s.AddScan(testing::RaycastScan("a", i + 1, x, 0.0, back ? std::numbers::pi : 0.0, walls));
    s.AddKeyframe(Kf("a", i + 1, x, 0.0, x >= 1.0 ? Walls(101, 20) : Walls(1, 20)));
  }
  const uint64_t room2 = *s.PlaceOf({"b", 1});
  ASSERT_EQ(*s.PlaceOf({"a", 5}), room2) << "joined before the door";
  ASSERT_EQ(*s.PlaceOf({"a", 18}), room2) << "still in it after the door on the way out";
  for (uint64_t id = 7; id <= 15; ++id) EXPECT_EQ(*s.PlaceOf({"a", id}), room2) << "keyframe " << id << " stood in room 2";
  EXPECT_EQ(LivePlaces(s), 2u) << "room 1 and room 2, no third";
}

TEST(DoorwayExcursion, OffWhenDisabled) {
  St360Options o = AllClosuresMerge();
  o.doorway.excursions = false;
  St360Segmenter s(o);
  LookThroughDoorUnseen(s);
  EXPECT_EQ(*s.PlaceOf({"a", 8}), *s.PlaceOf({"a", 1}));
  EXPECT_EQ(LivePlaces(s), 1u);
}

TEST(DoorwayMerge, OffWhenDisabled) {
  St360Options o = Twins();
  o.place_match.enabled = true;
  o.loop_closure.max_p_change = 1.0;
  o.doorway.enabled = false;
  St360Segmenter s(o);
  WalkThroughDoorAndBack(s, /*scans=*/true);
  s.AddLoopClosure(Closure("a", 12, "a", 5));
  EXPECT_EQ(*s.PlaceOf({"a", 12}), *s.PlaceOf({"a", 5}));
}

TEST(LocalConsistency, AYoungPlaceSurroundedByAnotherJoinsIt) {
  St360Options o = Twins();
  o.local_consistency.enabled = true;
  St360Segmenter s(o);
  for (uint64_t i = 0; i < 11; ++i) s.AddKeyframe(Kf("b", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  // Robot a starts in the middle of b's room; without place matching it opens a place of its own,
  // which its vital frames (b's, sharing every landmark) vote back into b's place.
  s.AddKeyframe(Kf("a", 1, 2.5, 0.2, Walls(1, 20)));
  EXPECT_EQ(LivePlaces(s), 1u);
  EXPECT_EQ(*s.PlaceOf({"a", 1}), *s.PlaceOf({"b", 1}));
}

TEST(LocalConsistency, OffLeavesTheYoungPlace) {
  St360Segmenter s(Twins());
  for (uint64_t i = 0; i < 11; ++i) s.AddKeyframe(Kf("b", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  s.AddKeyframe(Kf("a", 1, 2.5, 0.2, Walls(1, 20)));
  EXPECT_EQ(LivePlaces(s), 2u);
}

// Room A's walls 1..20 with a chair, then a view sharing 14 of 26 landmarks (P_Co = 0.46) with
// the same chair: a marginal co-visibility change that the object cue vetoes (0.85 x 0.46 < 0.4).
size_t PlacesOfAMarginalChange(St360Options options) {
  options.change.max_detection_wait_keyframes = 3;  // decide with the detections
  St360Segmenter s(options);
  for (uint64_t i = 0; i < 8; ++i) {
    s.AddKeyframe(Kf("r", i + 1, 0.5 * i, 0.0, i < 4 ? Walls(1, 20) : Walls(7, 20)));
    s.AddDetections(Dets("r", i + 1, {56}));
  }
  return LivePlaces(s);
}

TEST(Ablation, WithoutObjectsAMarginalChangeMakesAPlace) {
  EXPECT_EQ(PlacesOfAMarginalChange(Twins()), 1u);
  EXPECT_EQ(PlacesOfAMarginalChange(WithAblation(Twins(), Ablation::kNoObjects)), 2u);
}

TEST(Ablation, WithoutCovisibilityNewWallsWithTheSameObjectsAreNoChange) {
  auto places = [](St360Options o) {
    o.change.max_detection_wait_keyframes = 3;
    St360Segmenter s(o);
    for (uint64_t i = 0; i < 8; ++i) {
      s.AddKeyframe(Kf("r", i + 1, 0.5 * i, 0.0, i < 4 ? Walls(1, 20) : Walls(101, 20)));
      s.AddDetections(Dets("r", i + 1, {56, 60}));
    }
    return LivePlaces(s);
  };
  EXPECT_EQ(places(Twins()), 2u);
  EXPECT_EQ(places(WithAblation(Twins(), Ablation::kNoCovisibility)), 1u);
}

TEST(Ablation, PaperWeightsLetObjectsAloneMakeAChange) {
  // Same walls, a chair then a sink: Eq. 6 gives (0 + 1) / 2 = 0.5, not above 0.5; one more
  // landmark changed tips it. Our veto rule never lets objects alone make a place.
  auto places = [](St360Options o) {
    o.change.max_detection_wait_keyframes = 3;
    o.local_consistency.enabled = false;  // the change test alone
    St360Segmenter s(o);
    for (uint64_t i = 0; i < 8; ++i) {
      s.AddKeyframe(Kf("r", i + 1, 0.5 * i, 0.0, i < 4 ? Walls(1, 20) : Walls(2, 20)));
      s.AddDetections(Dets("r", i + 1, {static_cast<uint16_t>(i < 4 ? 56 : 71)}));
    }
    return LivePlaces(s);
  };
  EXPECT_EQ(places(Twins(St360Options::Paper())), 2u);
  EXPECT_EQ(places(Twins()), 1u);
}

}  // namespace
}  // namespace placegraph::mapping::st360
