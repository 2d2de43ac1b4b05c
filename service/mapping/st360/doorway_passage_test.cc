#include "service/mapping/st360/doorway_passage.h"

#include <gtest/gtest.h>

#include "service/mapping/st360/test_scans.h"

namespace placegraph::mapping::st360 {
namespace {

uint64_t Same(uint64_t place) { return place; }

TEST(DoorwayPassage, AStepIsJudgedWithTheScanOfTheKeyframeItStartsFrom) {
  DoorwayOptions options;
  DoorwayPassage passage(options);
  passage.KeepScan(7, ToScanPoints(testing::RaycastScan("r", 7, 0.0, 0.0, 0.0, testing::WallWithDoor(1.0, 0.9))));
  EXPECT_TRUE(passage.StepCrosses(7, Eigen::Vector2d(2.0, 0.0))) << "through the 0.9 m door at x = 1";
  EXPECT_FALSE(passage.StepCrosses(7, Eigen::Vector2d(0.5, 0.0))) << "stops short of it";
  EXPECT_FALSE(passage.StepCrosses(8, Eigen::Vector2d(2.0, 0.0))) << "no scan of keyframe 8";
}

TEST(DoorwayPassage, APassageLeadsFromThePlaceBeforeTheDoorToThePlaceSettleKeyframesAfterIt) {
  DoorwayOptions options;  // settle 4, lookback 2
  DoorwayPassage passage(options);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(passage.OnPlaced(/*place=*/1, Same));
  EXPECT_FALSE(passage.OnDoorwayStep(Eigen::Vector2d(1.0, 0.0), /*seq=*/10, /*current=*/1));
  // The change test fired at the door: a sliver (2), then the room (3).
  EXPECT_FALSE(passage.OnPlaced(2, Same));  // the keyframe the step reached
  EXPECT_FALSE(passage.OnPlaced(3, Same));
  EXPECT_FALSE(passage.OnPlaced(3, Same));
  const auto ended = passage.OnPlaced(3, Same);
  ASSERT_TRUE(ended) << "the far side is read settle_keyframes keyframes from the step, its own counted";
  EXPECT_EQ(ended->from, 1u);
  EXPECT_EQ(ended->first, 10u);
  EXPECT_FALSE(passage.OnPlaced(3, Same)) << "ended once";
}

TEST(DoorwayPassage, StepsCloseInTimeAndPlaceAreOnePassageAndAFarDoorEndsTheOpenOne) {
  DoorwayOptions options;
  DoorwayPassage passage(options);
  passage.OnPlaced(1, Same);
  EXPECT_FALSE(passage.OnDoorwayStep(Eigen::Vector2d(1.0, 0.0), 10, 1));
  passage.OnPlaced(1, Same);
  EXPECT_FALSE(passage.OnDoorwayStep(Eigen::Vector2d(1.3, 0.0), 11, 1)) << "the same doorway, a step later";
  passage.OnPlaced(2, Same);
  const auto ended = passage.OnDoorwayStep(Eigen::Vector2d(1.3 + options.same_doorway_m + 1.0, 0.0), 12, 2);
  ASSERT_TRUE(ended) << "the next doorway came first";
  EXPECT_EQ(ended->first, 10u);
  EXPECT_EQ(ended->door, Eigen::Vector2d(1.0, 0.0));
}

TEST(DoorwayPassage, InAndBackOutThroughTheSameDoorIsAnExcursion) {
  DoorwayOptions options;
  DoorwayPassage passage(options);
  const DoorwayPassage::Ended in{.from = 1, .first = 10, .door = Eigen::Vector2d(1.0, 0.0)};
  EXPECT_FALSE(passage.ChangedNoPlace(1, in)) << "in, perhaps";
  const DoorwayPassage::Ended out{.from = 1, .first = 20, .door = Eigen::Vector2d(1.2, 0.0)};
  const auto excursion = passage.ChangedNoPlace(1, out);
  ASSERT_TRUE(excursion);
  EXPECT_EQ(excursion->place, 1u);
  EXPECT_EQ(excursion->first, 10u);
  EXPECT_FALSE(passage.ChangedNoPlace(1, out)) << "that excursion is over; this one may begin another";

  passage.ForgetExcursion();
  EXPECT_FALSE(passage.ChangedNoPlace(1, in));
  const DoorwayPassage::Ended elsewhere{.from = 1, .first = 30, .door = Eigen::Vector2d(9.0, 0.0)};
  EXPECT_FALSE(passage.ChangedNoPlace(1, elsewhere)) << "another door: the way into another room";

  DoorwayOptions off;
  off.excursions = false;
  DoorwayPassage no_excursions(off);
  EXPECT_FALSE(no_excursions.ChangedNoPlace(1, in));
  EXPECT_FALSE(no_excursions.ChangedNoPlace(1, out));
}

TEST(DoorwayPassage, LeavingThePlaceEndsAnOpenExcursion) {
  DoorwayOptions options;
  DoorwayPassage passage(options);
  const DoorwayPassage::Ended in{.from = 1, .first = 10, .door = Eigen::Vector2d(1.0, 0.0)};
  passage.ChangedNoPlace(1, in);
  passage.OnPlaced(2, Same);  // the robot is in another place now
  EXPECT_FALSE(passage.ChangedNoPlace(1, in)) << "remembered afresh, not returned";
}

}  // namespace
}  // namespace placegraph::mapping::st360
