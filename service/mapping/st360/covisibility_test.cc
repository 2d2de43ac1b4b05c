#include "service/mapping/st360/covisibility.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

TEST(CovisibilityRatio, IsCommonOverAllObserved) {
  // 360ST Eq. 1: common {3, 4} = 2, only reference {1, 2} = 2, only current {5, 6, 7} = 3.
  const std::vector<uint64_t> current = {3, 4, 5, 6, 7};
  const std::vector<uint64_t> reference = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(CovisibilityRatio(current, reference), 2.0 / 7.0);
}

TEST(CovisibilityRatio, IdenticalSetsGiveOne) {
  const std::vector<uint64_t> ids = {10, 20, 30};
  EXPECT_DOUBLE_EQ(CovisibilityRatio(ids, ids), 1.0);
}

TEST(CovisibilityRatio, DisjointSetsGiveZero) {
  EXPECT_DOUBLE_EQ(CovisibilityRatio(std::vector<uint64_t>{1, 2}, std::vector<uint64_t>{3, 4}), 0.0);
}

TEST(CovisibilityRatio, IsSymmetric) {
  const std::vector<uint64_t> a = {1, 2, 3, 9};
  const std::vector<uint64_t> b = {2, 3, 4};
  EXPECT_DOUBLE_EQ(CovisibilityRatio(a, b), CovisibilityRatio(b, a));
}

TEST(CovisibilityRatio, BothEmptyGiveZero) {
  EXPECT_DOUBLE_EQ(CovisibilityRatio(std::vector<uint64_t>{}, std::vector<uint64_t>{}), 0.0);
}

TEST(NormalizedLandmarkIds, SortsAndDropsDuplicates) {
  EXPECT_EQ(NormalizedLandmarkIds({5, 1, 5, 3, 1}), (std::vector<uint64_t>{1, 3, 5}));
}

TEST(CalibratedCovisibility, DividesBySameSpotRatioAndStopsAtOne) {
  EXPECT_DOUBLE_EQ(CalibratedCovisibility(0.4, 1.0), 0.4);   // a tracker that misses nothing
  EXPECT_DOUBLE_EQ(CalibratedCovisibility(0.4, 0.5), 0.8);   // one that re-observes half of a spot
  EXPECT_DOUBLE_EQ(CalibratedCovisibility(0.6, 0.5), 1.0);
}

TEST(CovisibilityChangeProbability, IsOneMinusRCo) {
  EXPECT_DOUBLE_EQ(CovisibilityChangeProbability(1.0), 0.0);  // the same view: no change
  EXPECT_DOUBLE_EQ(CovisibilityChangeProbability(0.0), 1.0);  // nothing shared
  EXPECT_DOUBLE_EQ(CovisibilityChangeProbability(0.25), 0.75);
}

}  // namespace
}  // namespace placegraph::mapping::st360
