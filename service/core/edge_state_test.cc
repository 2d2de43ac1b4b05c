#include "service/core/edge_state.h"

#include <cmath>

#include <gtest/gtest.h>

namespace placegraph::core {
namespace {

TEST(TraversalTimes, EmptyHasNoTimes) {
  TraversalTimes t;
  EXPECT_EQ(t.MeanS(), 0.0);
  EXPECT_EQ(t.QuantileS(0.5), 0.0);
}

TEST(TraversalTimes, MeanAndStddevOfTheAddedTimes) {
  TraversalTimes t;
  for (double s : {10.0, 12.0, 14.0}) t.Add(s);
  EXPECT_EQ(t.count, 3u);
  EXPECT_DOUBLE_EQ(t.MeanS(), 12.0);
  EXPECT_NEAR(t.StddevS(), std::sqrt(8.0 / 3.0), 1e-9);
  EXPECT_EQ(t.min_s, 10.0);
  EXPECT_EQ(t.max_s, 14.0);
}

TEST(TraversalTimes, BinsDoubleFromAQuarterSecond) {
  EXPECT_EQ(TraversalTimes::BinOf(0.1), 0);
  EXPECT_EQ(TraversalTimes::BinOf(0.25), 1);
  EXPECT_EQ(TraversalTimes::BinOf(0.49), 1);
  EXPECT_EQ(TraversalTimes::BinOf(0.5), 2);
  EXPECT_EQ(TraversalTimes::BinOf(1e9), TraversalTimes::kBins - 1);
}

TEST(TraversalTimes, QuantilesStayWithinTheSeenRangeAndOrder) {
  TraversalTimes t;
  for (int i = 0; i < 90; ++i) t.Add(10.0);
  for (int i = 0; i < 10; ++i) t.Add(100.0);
  const double p50 = t.QuantileS(0.5), p90 = t.QuantileS(0.9), p99 = t.QuantileS(0.99);
  EXPECT_GE(p50, 10.0);
  EXPECT_LT(p50, 16.0);  // the 8-16 s bin
  EXPECT_LE(p50, p90);
  EXPECT_GE(p99, 64.0);  // the 64-128 s bin
  EXPECT_LE(p99, 100.0);
}

TEST(TraversalTimes, AddAllIsTheSameAsAddingEachTime) {
  TraversalTimes one, other, each;
  for (double s : {2.0, 9.0}) {
    one.Add(s);
    each.Add(s);
  }
  for (double s : {0.125, 30.0, 4.0}) {  // exact in binary: sums in any order agree
    other.Add(s);
    each.Add(s);
  }
  one.AddAll(other);
  EXPECT_EQ(one, each);
  TraversalTimes empty;
  empty.AddAll(other);
  EXPECT_EQ(empty, other) << "into an empty edge: min and max are the other's";
}

}  // namespace
}  // namespace placegraph::core
