#include "service/mapping/st360/weighted_hamming_distance.h"

#include <gtest/gtest.h>

namespace placegraph::mapping::st360 {
namespace {

constexpr double kTh = 0.5;
constexpr uint16_t kChair = 56, kTable = 60, kTv = 62, kSink = 71, kFridge = 72;

ClassCounts Counts(std::initializer_list<std::pair<uint16_t, uint32_t>> entries) {
  ClassCounts c;
  for (auto [id, n] : entries) c.Add(id, n);
  return c;
}

TEST(WeightedHammingDistance, WeighsClassesSeenInOneFrameByTheirShareOfAllObjects) {
  // Current: 2 chairs, 1 table; reference: 1 chair, 2 tvs. All objects: 6.
  // Chair in both (I = 0); table only in current: w = 1/6; tv only in reference: w = 2/6.
  const ClassCounts current = Counts({{kChair, 2}, {kTable, 1}});
  const ClassCounts reference = Counts({{kChair, 1}, {kTv, 2}});
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(current, reference, kTh), 3.0 / 6.0);
}

TEST(WeightedHammingDistance, SameClassesGiveZeroWhateverTheCounts) {
  // Eq. 5: (N_ref - th)(N_cur - th) > 0 for 1 and 7 objects alike: counts do not matter.
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(Counts({{kChair, 7}, {kTv, 1}}), Counts({{kChair, 1}, {kTv, 3}}), kTh), 0.0);
}

TEST(WeightedHammingDistance, DisjointClassesGiveOne) {
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(Counts({{kSink, 2}}), Counts({{kFridge, 1}, {kChair, 4}}), kTh), 1.0);
}

TEST(WeightedHammingDistance, OneEmptyFrameGivesOne) {
  // Every class present is present in one frame only, and Eq. 4's weights sum to 1.
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(Counts({{kChair, 3}}), ClassCounts(), kTh), 1.0);
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(ClassCounts(), Counts({{kTv, 1}}), kTh), 1.0);
}

TEST(WeightedHammingDistance, BothEmptyGiveZero) {
  // Eq. 4 is 0/0: no object, no semantic difference.
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(ClassCounts(), ClassCounts(), kTh), 0.0);
}

TEST(WeightedHammingDistance, ThresholdOnlySeparatesNoneFromSome) {
  // Any th in (0, 1) gives the same answer for integer counts.
  const ClassCounts a = Counts({{kChair, 1}, {kTable, 2}});
  const ClassCounts b = Counts({{kChair, 2}});
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(a, b, 0.1), 2.0 / 5.0);
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(a, b, 0.9), 2.0 / 5.0);
}

TEST(WeightedHammingDistance, IsSymmetric) {
  const ClassCounts a = Counts({{kChair, 1}, {kSink, 3}});
  const ClassCounts b = Counts({{kChair, 2}, {kTv, 1}});
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(a, b, kTh), WeightedHammingDistance(b, a, kTh));
}

TEST(WeightedHammingDistance, SparseMatchesTheDense80ClassFormula) {
  std::array<uint32_t, core::kObjectClassCount> cur{}, ref{};
  cur[0] = 1; cur[kChair] = 2; cur[79] = 4;
  ref[kChair] = 1; ref[kTv] = 3; ref[79] = 1;
  // Dense Eq. 3-5 by hand: total 12; class 0 only in current (1), tv only in reference (3).
  EXPECT_DOUBLE_EQ(WeightedHammingDistance(ClassCounts::FromDense(cur), ClassCounts::FromDense(ref), kTh), 4.0 / 12.0);
}

}  // namespace
}  // namespace placegraph::mapping::st360
