#include "service/mapping/st360/scene_reference_selector.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

Eigen::Vector2d At(double x) { return {x, 0.0}; }

// Algorithm 1 as written: D > 1 m (the defaults depart from it, DEPARTURES.md §10).
SceneReferenceOptions Algorithm1() {
  SceneReferenceOptions o;
  o.min_translation_m = 1.0;
  return o;
}

TEST(SceneReferenceSelector, PicksTheNearestKeyframeMoreThanOneMetreAway) {
  SceneReferenceSelector s{Algorithm1()};
  s.Add(0, At(0.0), /*leads_place=*/true);
  s.Add(1, At(0.5), false);
  s.Add(2, At(1.0), false);
  s.Add(3, At(1.5), false);
  // From x = 2.0: keyframe 2 is exactly 1 m away (not > 1), keyframe 1 at 1.5 m is the nearest.
  EXPECT_EQ(s.Select(At(2.0)), 1u);
}

TEST(SceneReferenceSelector, PrefersTheNewestOfEquallyNearKeyframes) {
  SceneReferenceSelector s{Algorithm1()};
  s.Add(0, At(0.0), true);
  s.Add(1, At(4.0), false);
  s.Add(2, At(0.0), false);  // back where it started
  EXPECT_EQ(s.Select(At(2.0)), 2u);
}

TEST(SceneReferenceSelector, AvoidsTheTrapOfFig3) {
  // Keyframes 0..3 in place A, keyframe 4 (x = 2.0) started place B. At x = 2.5 the distance rule
  // alone picks keyframe 2 (1.5 m, in A): comparing with it would start a third place. Lines 7-10
  // move the reference to B's first keyframe.
  SceneReferenceSelector s{Algorithm1()};
  s.Add(0, At(0.0), true);
  s.Add(1, At(0.5), false);
  s.Add(2, At(1.0), false);
  s.Add(3, At(1.5), false);
  s.Add(4, At(2.0), /*leads_place=*/true);
  EXPECT_EQ(s.Select(At(2.5)), 4u);
  s.Add(5, At(2.5), false);
  s.Add(6, At(3.0), false);
  s.Add(7, At(3.5), false);
  // Further on the nearest keyframe beyond 1 m is newer than B's start: the distance rule holds.
  EXPECT_EQ(s.Select(At(4.0)), 5u);
}

TEST(SceneReferenceSelector, FallsBackToTheNewestPlaceStartWhenNothingIsFarEnough) {
  SceneReferenceSelector s{Algorithm1()};
  s.Add(0, At(0.0), true);
  s.Add(1, At(0.2), false);  // turning in place
  EXPECT_EQ(s.Select(At(0.3)), 0u);
}

TEST(SceneReferenceSelector, NothingRememberedGivesNothing) {
  SceneReferenceSelector s{Algorithm1()};
  EXPECT_FALSE(s.Select(At(0.0)));
}

TEST(SceneReferenceSelector, IgnoresKeyframesBeyondTheSearchRadius) {
  SceneReferenceOptions o = Algorithm1();
  o.search_radius_m = 2.0;
  SceneReferenceSelector s{o};
  s.Add(0, At(0.0), true);
  s.Add(1, At(10.0), false);
  // Keyframe 1 is 1.5 m away; keyframe 0 (10 m) is outside the bounded search.
  EXPECT_EQ(s.Select(At(8.5)), 1u);
  EXPECT_EQ(s.Select(At(5.0)), 0u) << "nothing within 2 m: the newest place start";
}

}  // namespace
}  // namespace placegraph::mapping::st360
