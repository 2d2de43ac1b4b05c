#include "service/mapping/st360/st360_segmenter.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "service/mapping/st360/test_keyframes.h"

namespace placegraph::mapping::st360 {
namespace {

using testing::Dets;
using testing::Kf;
using testing::Walls;
using Kind = core::PlaceChange::Kind;

// Decisions at once, so each test reads what one AddKeyframe did.
St360Options Immediate(St360Options o = {}) {
  o.change.max_detection_wait_keyframes = 0;
  return o;
}

size_t LivePlaces(const PlaceSegmenterInterface& s) {
  return std::count_if(s.places().begin(), s.places().end(), [](const auto& p) { return p.second.merged_into == 0; });
}

bool Reported(const std::vector<core::PlaceChange>& changes, Kind kind) {
  return std::any_of(changes.begin(), changes.end(), [&](const core::PlaceChange& c) { return c.kind == kind; });
}

// One robot walks along x every 0.5 m: six keyframes see room A's walls, then six see room B's.
void WalkTwoRooms(St360Segmenter& s, const std::string& robot = "r") {
  for (uint64_t i = 0; i < 12; ++i) s.AddKeyframe(Kf(robot, i + 1, 0.5 * i, 0.0, i < 6 ? Walls(1, 20) : Walls(101, 20)));
}

TEST(St360Segmenter, APatrolKeepsTheLandmarksOfABoundedNumberOfKeyframes) {
  for (const bool release : {true, false}) {
    St360Options o;
    o.release_landmarks = release;
    St360Segmenter s(o);
    // Back and forth along a 4 m corridor, 100 times: 800 keyframes on the same few cells.
    uint64_t id = 0;
    for (int pass = 0; pass < 100; ++pass) {
      for (int i = 0; i < 8; ++i) {
        const double x = 0.5 * (pass % 2 == 0 ? i : 7 - i);
        s.AddKeyframe(Kf("r", ++id, x, 0.0, Walls(1, 30)));
      }
    }
    s.Flush();
    if (release) {
      EXPECT_LT(s.keyframes_with_landmarks(), 100u) << "the grids hold 8 per 1 m cell; the rest are freed";
    } else {
      EXPECT_EQ(s.keyframes_with_landmarks(), 800u);
    }
    EXPECT_EQ(*s.PlaceOf({"r", 1}), *s.PlaceOf({"r", id})) << "one corridor either way";
  }
}

TEST(St360Segmenter, ASceneChangeMakesOnePlaceNotTwo) {
  // Keyframe 8 (x = 3.5) has keyframe 5 (x = 2.0, room A) as its nearest keyframe beyond 1 m:
  // compared with it, it would open a third place (the trap of Fig. 3). Algorithm 1 compares it
  // with keyframe 7, the first of room B's place.
  for (const St360Options& o : {Immediate(), Immediate(St360Options::Paper())}) {
    St360Segmenter s(o);
    WalkTwoRooms(s);
    s.Flush();
    EXPECT_EQ(LivePlaces(s), 2u);
    const uint64_t a = *s.PlaceOf({"r", 1}), b = *s.PlaceOf({"r", 12});
    EXPECT_NE(a, b);
    EXPECT_EQ(*s.PlaceOf({"r", 6}), a);
    EXPECT_EQ(*s.PlaceOf({"r", 7}), b);
    ASSERT_EQ(s.edges().size(), 1u) << "the robot walked from A to B";
    EXPECT_EQ(s.edges().begin()->second.traversals, 1u);
  }
}

TEST(St360Segmenter, ReportsPlacesAndEdgesAsTheyAppear) {
  St360Segmenter s(Immediate());
  const auto first = s.AddKeyframe(Kf("r", 1, 0.0, 0.0, Walls(1, 20)));
  EXPECT_TRUE(Reported(first, Kind::kPlaceCreated));
  for (uint64_t i = 1; i < 6; ++i) s.AddKeyframe(Kf("r", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  const auto change = s.AddKeyframe(Kf("r", 7, 3.0, 0.0, Walls(101, 20)));
  EXPECT_TRUE(Reported(change, Kind::kPlaceCreated));
  EXPECT_TRUE(Reported(change, Kind::kEdgeCreated));
}

TEST(St360Segmenter, PlaceSemanticsCountObjectsAndRobots) {
  St360Segmenter s(Immediate());
  s.AddKeyframe(Kf("r", 1, 0.0, 0.0, Walls(1, 20)));
  s.AddDetections(Dets("r", 1, {56, 56, 62}));
  s.AddKeyframe(Kf("r", 2, 0.5, 0.0, Walls(1, 20)));
  s.AddDetections(Dets("r", 2, {56, 72}));
  const core::Place& p = s.places().at(*s.PlaceOf({"r", 1}));
  EXPECT_EQ(p.keyframes.size(), 2u);
  EXPECT_EQ(p.object_counts[56], 2u);
  EXPECT_EQ(p.object_counts[62], 1u);
  EXPECT_EQ(p.object_counts[72], 1u);
  EXPECT_EQ(p.robots, (std::set<std::string>{"r"}));
  EXPECT_TRUE(p.centroid.isApprox(Eigen::Vector2d(0.25, 0.0)));
}

TEST(St360Segmenter, TwoRobotsInOneRoomMakeOnePlace) {
  St360Segmenter s(Immediate());
  for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("a", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  // Robot b starts in the same room a little later and walks across it.
  for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("b", i + 1, 0.2 + 0.5 * i, 0.3, Walls(1, 20)));
  s.Flush();
  EXPECT_EQ(LivePlaces(s), 1u);
  const core::Place& p = s.places().at(*s.PlaceOf({"b", 6}));
  EXPECT_EQ(p.robots, (std::set<std::string>{"a", "b"}));
  EXPECT_EQ(p.keyframes.size(), 12u);
}

TEST(St360Segmenter, ARobotEnteringAPlaceAnotherMadeJoinsIt) {
  St360Segmenter s(Immediate());
  WalkTwoRooms(s, "a");
  // Robot b walks the same two rooms later: its entry into B finds a's place B.
  WalkTwoRooms(s, "b");
  s.Flush();
  EXPECT_EQ(LivePlaces(s), 2u);
  EXPECT_EQ(*s.PlaceOf({"b", 12}), *s.PlaceOf({"a", 12}));
  ASSERT_EQ(s.edges().size(), 1u);
  EXPECT_EQ(s.edges().begin()->second.traversals, 2u);
}

TEST(St360Segmenter, WithoutPlaceMatchingEachRobotMakesItsOwnPlaces) {
  St360Options o = Immediate();
  o.place_match.enabled = false;
  o.local_consistency.enabled = false;
  o.global_merge.enabled = false;
  St360Segmenter s(o);
  for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("a", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("b", i + 1, 0.2 + 0.5 * i, 0.3, Walls(1, 20)));
  EXPECT_EQ(LivePlaces(s), 2u);
}

// Without place matching robot b's two keyframes in a's room make a place of their own, too small
// to keep; it joins a's once b has parked, while the rest of the fleet maps on.
TEST(St360Segmenter, APlaceARobotParkedInIsMergedOnceTheFleetMovesOn) {
  for (const int parked_after : {100, 0}) {
    St360Options o = Immediate();
    o.place_match.enabled = false;
    o.local_consistency.enabled = false;
    o.global_merge.parked_after_keyframes = parked_after;
    St360Segmenter s(o);
    for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("a", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
    for (uint64_t i = 0; i < 2; ++i) s.AddKeyframe(Kf("b", i + 1, 1.2 + 0.4 * i, 0.3, Walls(1, 20)));
    s.Flush();
    ASSERT_NE(*s.PlaceOf({"b", 1}), *s.PlaceOf({"a", 1})) << "b is still in it";
    // a patrols its room; b sends nothing more.
    for (uint64_t i = 6; i < 6 + 120; ++i) s.AddKeyframe(Kf("a", i + 1, 0.5 * (i % 6), 0.0, Walls(1, 20)));
    s.Flush();
    if (parked_after > 0) {
      EXPECT_EQ(*s.PlaceOf({"b", 1}), *s.PlaceOf({"a", 1})) << "parked: its place is merged like any";
      EXPECT_EQ(LivePlaces(s), 1u);
    } else {
      EXPECT_NE(*s.PlaceOf({"b", 1}), *s.PlaceOf({"a", 1})) << "a robot holds its place for good";
    }
  }
}

TEST(St360Segmenter, ResumingFarAwayStartsAPlaceWithoutAnEdge) {
  St360Segmenter s(Immediate());
  for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("r", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  s.AddKeyframe(Kf("r", 7, 20.0, 0.0, Walls(201, 20), core::TrackingState::kRelocalized));
  EXPECT_EQ(LivePlaces(s), 2u);
  EXPECT_NE(*s.PlaceOf({"r", 7}), *s.PlaceOf({"r", 6}));
  EXPECT_TRUE(s.edges().empty()) << "how the robot got there is unknown";
  // Walking on from there connects normally.
  for (uint64_t i = 1; i < 6; ++i) s.AddKeyframe(Kf("r", 7 + i, 20.0 + 0.5 * i, 0.0, Walls(201, 20)));
  EXPECT_EQ(*s.PlaceOf({"r", 12}), *s.PlaceOf({"r", 7}));
}

TEST(St360Segmenter, ResumingNearbyStaysInThePlace) {
  St360Segmenter s(Immediate());
  for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("r", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  s.AddKeyframe(Kf("r", 7, 3.5, 0.0, Walls(1, 20), core::TrackingState::kRelocalized));
  EXPECT_EQ(*s.PlaceOf({"r", 7}), *s.PlaceOf({"r", 1}));
}

TEST(St360Segmenter, ResumingInAPlaceAnotherRobotMadeJoinsIt) {
  for (bool join : {true, false}) {
    St360Options o = Immediate();
    o.tracking_lost.join_known_place = join;
    o.local_consistency.enabled = false;  // it would fold the new place into a's afterwards
    St360Segmenter s(o);
    for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("a", i + 1, 20.0 + 0.5 * i, 0.0, Walls(201, 20)));
    for (uint64_t i = 0; i < 6; ++i) s.AddKeyframe(Kf("b", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
    s.AddKeyframe(Kf("b", 7, 21.0, 0.2, Walls(201, 20), core::TrackingState::kRelocalized));
    if (join) {
      EXPECT_EQ(*s.PlaceOf({"b", 7}), *s.PlaceOf({"a", 1}));
    } else {
      EXPECT_NE(*s.PlaceOf({"b", 7}), *s.PlaceOf({"a", 1})) << "the paper always starts a place";
    }
    EXPECT_TRUE(s.edges().empty());
  }
}

TEST(St360Segmenter, LostKeyframesGetNoPlace) {
  St360Segmenter s(Immediate());
  s.AddKeyframe(Kf("r", 1, 0.0, 0.0, Walls(1, 20)));
  s.AddKeyframe(Kf("r", 2, 0.5, 0.0, {}, core::TrackingState::kLost));
  EXPECT_FALSE(s.PlaceOf({"r", 2}));
  EXPECT_TRUE(s.PlaceOf({"r", 1}));
}

TEST(St360Segmenter, IgnoresRepeatedAndOutOfOrderKeyframes) {
  St360Segmenter s(Immediate());
  s.AddKeyframe(Kf("r", 5, 0.0, 0.0, Walls(1, 20)));
  EXPECT_TRUE(s.AddKeyframe(Kf("r", 5, 9.0, 0.0, Walls(101, 20))).empty());
  EXPECT_TRUE(s.AddKeyframe(Kf("r", 3, 9.0, 0.0, Walls(101, 20))).empty());
  EXPECT_FALSE(s.PlaceOf({"r", 3}));
  EXPECT_EQ(s.places().at(*s.PlaceOf({"r", 5})).keyframes.size(), 1u);
}

TEST(St360Segmenter, UnknownKeyframesHaveNoPlace) {
  St360Segmenter s(Immediate());
  EXPECT_FALSE(s.PlaceOf({"nobody", 1}));
  EXPECT_TRUE(s.AddLoopClosure({"test", "nobody", 1, "r", 2, {}, 1.f}).empty());
}

TEST(St360Segmenter, ADecisionWaitsForItsDetections) {
  St360Options o;
  o.change.max_detection_wait_keyframes = 2;
  St360Segmenter s(o);
  s.AddKeyframe(Kf("r", 1, 0.0, 0.0, Walls(1, 20)));
  EXPECT_FALSE(s.PlaceOf({"r", 1})) << "its DetectionSet may still come";
  const auto changes = s.AddDetections(Dets("r", 1, {56}));
  ASSERT_TRUE(s.PlaceOf({"r", 1}));
  EXPECT_TRUE(Reported(changes, Kind::kKeyframeAssigned)) << "decided in a later call: reported";
  EXPECT_EQ(s.places().at(*s.PlaceOf({"r", 1})).object_counts[56], 1u);
}

TEST(St360Segmenter, ADecisionWaitsOnlySoLong) {
  St360Options o;
  o.change.max_detection_wait_keyframes = 2;
  St360Segmenter s(o);
  for (uint64_t i = 0; i < 3; ++i) s.AddKeyframe(Kf("r", i + 1, 0.5 * i, 0.0, Walls(1, 20)));
  EXPECT_TRUE(s.PlaceOf({"r", 1})) << "two later keyframes came without its detections";
  EXPECT_FALSE(s.PlaceOf({"r", 3}));
  s.Flush();
  EXPECT_TRUE(s.PlaceOf({"r", 3}));
}

TEST(St360Segmenter, DetectionsBeforeTheirKeyframeAreKept) {
  St360Options o;
  o.change.max_detection_wait_keyframes = 2;
  St360Segmenter s(o);
  s.AddDetections(Dets("r", 1, {72}));
  s.AddKeyframe(Kf("r", 1, 0.0, 0.0, Walls(1, 20)));
  ASSERT_TRUE(s.PlaceOf({"r", 1})) << "its detections were already there";
  EXPECT_EQ(s.places().at(*s.PlaceOf({"r", 1})).object_counts[72], 1u);
}

TEST(St360Segmenter, LateDetectionsUpdateThePlace) {
  St360Segmenter s(Immediate());
  s.AddKeyframe(Kf("r", 1, 0.0, 0.0, Walls(1, 20)));
  const auto changes = s.AddDetections(Dets("r", 1, {62, 62}));
  EXPECT_TRUE(Reported(changes, Kind::kPlaceUpdated));
  EXPECT_EQ(s.places().at(*s.PlaceOf({"r", 1})).object_counts[62], 2u);
  EXPECT_TRUE(s.AddDetections(Dets("r", 1, {1})).empty()) << "a second set for one keyframe is ignored";
}

// A tracker that keeps 60 % of the landmarks in view, a different 60 % each keyframe.
std::vector<uint64_t> Lossy(uint64_t first, uint64_t count, uint64_t keyframe) {
  std::vector<uint64_t> kept;
  for (uint64_t id : Walls(first, count)) {
    if ((id * 7 + keyframe * 3) % 5 >= 2) kept.push_back(id);
  }
  return kept;
}

TEST(St360Segmenter, ALossyTrackerDoesNotSplitARoom) {
  // The robot turns on the spot (which teaches how alike one spot looks to this tracker), then
  // crosses the room; its views share about 43 % of their landmarks, P_Co 0.57 uncalibrated.
  auto places = [](bool calibrate) {
    St360Options o = Immediate();
    o.calibration.enabled = calibrate;
    o.place_match.enabled = false;
    o.local_consistency.enabled = false;
    o.global_merge.enabled = false;
    St360Segmenter s(o);
    uint64_t id = 1;
    for (int i = 0; i < 40; ++i, ++id) s.AddKeyframe(Kf("r", id, 0.0, 0.0, Lossy(1, 60, id)));
    for (int i = 1; i <= 10; ++i, ++id) s.AddKeyframe(Kf("r", id, 0.5 * i, 0.0, Lossy(1, 60, id)));
    return LivePlaces(s);
  };
  EXPECT_EQ(places(true), 1u);
  EXPECT_GT(places(false), 1u);
}

}  // namespace
}  // namespace placegraph::mapping::st360
