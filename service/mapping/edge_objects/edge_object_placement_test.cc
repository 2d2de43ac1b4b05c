#include "service/mapping/edge_objects/edge_object_placement.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::edge_objects {
namespace {

// Table 1's edge 4 -> 5, laid along x from junction 4 at (10, 2).
EdgeGeometry Edge45() { return {2, 4, 5, {10, 2}, {20, 2}}; }

TEST(PlaceOnEdge, DoorsOnBothSidesHaveOppositeLateralDistances) {
  const auto left = PlaceOnEdge(Edge45(), {13, 3.87});
  const auto right = PlaceOnEdge(Edge45(), {13, 0.13});
  ASSERT_TRUE(left && right);
  EXPECT_NEAR(left->d_n_m, 3, 1e-12);
  EXPECT_NEAR(left->d_e_m, 1.87, 1e-12) << "left of 4 -> 5 is positive";
  EXPECT_NEAR(right->d_e_m, -1.87, 1e-12);
}

TEST(PlaceOnEdge, AnObjectBehindTheReferenceJunctionIsNegative) {
  const auto door = PlaceOnEdge(Edge45(), {9.45, 1.78});  // Table 1's last door: d_n = -0.55, d_e = -0.22
  ASSERT_TRUE(door);
  EXPECT_NEAR(door->d_n_m, -0.55, 1e-12);
  EXPECT_NEAR(door->d_e_m, -0.22, 1e-12);
}

TEST(PlaceOnEdge, AnEdgeWhoseEndsCoincideHasNoDirection) {
  EXPECT_FALSE(PlaceOnEdge({1, 1, 2, {0, 0}, {0, 0}}, {1, 1}).has_value());
}

TEST(AlongEdge, ARobotBesideTheSegmentIsOnItAndOneFarBeyondIsNot) {
  EXPECT_TRUE(AlongEdge(Edge45(), {15, 2.5}, 1));
  EXPECT_TRUE(AlongEdge(Edge45(), {20.5, 2}, 1)) << "the ends count, with the margin";
  EXPECT_FALSE(AlongEdge(Edge45(), {23, 2}, 1));
  EXPECT_FALSE(AlongEdge(Edge45(), {15, 5}, 1));
}

TEST(TravelSign, AwayFromTheReferenceIsPositive) {
  EXPECT_EQ(TravelSign(Edge45(), {1, 0.1}), 1);
  EXPECT_EQ(TravelSign(Edge45(), {-1, 0}), -1);
}

TEST(VisibilityFlag, FollowsTable1) {
  EXPECT_EQ(VisibilityFlag(true, false), 1);
  EXPECT_EQ(VisibilityFlag(false, true), -1);
  EXPECT_EQ(VisibilityFlag(true, true), 0);
}

}  // namespace
}  // namespace placegraph::mapping::edge_objects
