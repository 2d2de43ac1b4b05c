#include "service/mapping/localization/object_correspondence.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "service/mapping/localization/table1_edge_4_5_fixture.h"

namespace placegraph::mapping::localization {
namespace {

using ::testing::DoubleNear;
using ::testing::ElementsAre;

std::vector<PlacedObject> Sorted(std::vector<PlacedObject> v) {
  SortForCorrespondence(v);
  return v;
}

// Table 1's annotated objects visible travelling 4 -> 5 (visibility 1 or 0), and the detections.
std::vector<PlacedObject> AnnotatedTowards5() {
  std::vector<PlacedObject> v;
  for (const auto& row : table1::Annotated()) {
    if (row.visibility != -1) v.push_back({row.class_id, row.d_n_m});
  }
  return Sorted(v);
}
std::vector<PlacedObject> DetectedTowards5() {
  std::vector<PlacedObject> v;
  for (const auto& o : table1::Detected()) v.push_back({o.class_id, o.d_n_m});
  return Sorted(v);
}

TEST(FindCorrespondence, Table1GivesTable2sFivePairsAndThreeUnmatched) {
  const ObjectCorrespondence c = FindCorrespondence(AnnotatedTowards5(), DetectedTowards5(), {});
  std::vector<double> d_o = c.d_o;
  std::sort(d_o.begin(), d_o.end());
  EXPECT_THAT(d_o, ElementsAre(DoubleNear(0.26, 1e-5), DoubleNear(0.56, 1e-5), DoubleNear(1.69, 1e-5),
                               DoubleNear(2.51, 1e-5), DoubleNear(12.70, 1e-5)));
  EXPECT_EQ(c.unmatched, 3u);
  EXPECT_NEAR(c.sum_d_o, 17.72, 1e-5);
}

TEST(FindCorrespondence, ObjectsOfDifferentClassesAreNeverPaired) {
  const auto c = FindCorrespondence(Sorted({{1, 2.0}}), Sorted({{2, 2.0}}), {});
  EXPECT_TRUE(c.d_o.empty());
  EXPECT_EQ(c.unmatched, 2u);
}

TEST(FindCorrespondence, PairsFartherThanTheGateAreNotMade) {
  CorrespondenceParams p;
  p.gate_m = 5.0;
  const auto c = FindCorrespondence(Sorted({{1, 3.0}}), Sorted({{1, 15.7}}), p);
  EXPECT_TRUE(c.d_o.empty());
  EXPECT_EQ(c.unmatched, 2u);
}

TEST(FindCorrespondence, AnnotatedObjectsOutsideTheWindowTakeNoPart) {
  CorrespondenceParams p;
  p.window_lo_m = 4.0;  // the robot started 4 m into the edge
  p.annotated_shift_m = 4.0;
  const auto c = FindCorrespondence(Sorted({{1, 1.0}, {1, 6.0}}), Sorted({{1, 2.1}}), p);
  ASSERT_EQ(c.d_o.size(), 1u);
  EXPECT_NEAR(c.d_o[0], 0.1, 1e-12);  // 6 m on the edge is 2 m from the start
  EXPECT_EQ(c.unmatched, 0u);
}

// The cost the correspondence minimises, over every matching, by brute force.
double BestCostByBruteForce(const std::vector<PlacedObject>& a, const std::vector<PlacedObject>& b,
                            const CorrespondenceParams& p) {
  const double alone = std::log(1 / p.f_i);
  std::vector<bool> used(b.size());
  std::function<double(size_t)> best = [&](size_t i) -> double {
    if (i == a.size()) {
      double rest = 0;
      for (size_t j = 0; j < b.size(); ++j) rest += used[j] ? 0 : alone;
      return rest;
    }
    double cost = alone + best(i + 1);
    for (size_t j = 0; j < b.size(); ++j) {
      const double d = std::abs(a[i].d_n_m - b[j].d_n_m);
      if (used[j] || b[j].class_id != a[i].class_id || d > p.gate_m) continue;
      used[j] = true;
      cost = std::min(cost, p.gamma1 * d + best(i + 1));
      used[j] = false;
    }
    return cost;
  };
  return best(0);
}

TEST(FindCorrespondence, EqualsTheBestOfAllMatchingsOnRandomSets) {
  std::mt19937 rng(20);
  std::uniform_int_distribution<int> count(0, 5), cls(1, 2);
  std::uniform_real_distribution<double> d(-2, 25);
  CorrespondenceParams p;
  p.gamma1 = 0.05;  // large enough that leaving pairs alone sometimes wins
  p.gate_m = 8;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<PlacedObject> a, b;
    for (int i = count(rng); i > 0; --i) a.push_back({static_cast<uint16_t>(cls(rng)), d(rng)});
    for (int i = count(rng); i > 0; --i) b.push_back({static_cast<uint16_t>(cls(rng)), d(rng)});
    SortForCorrespondence(a);
    SortForCorrespondence(b);
    const auto c = FindCorrespondence(a, b, p);
    const double cost = p.gamma1 * c.sum_d_o + std::log(1 / p.f_i) * c.unmatched;
    EXPECT_NEAR(cost, BestCostByBruteForce(a, b, p), 1e-9) << "trial " << trial;
    EXPECT_EQ(c.unmatched + 2 * c.d_o.size(), a.size() + b.size());
    EXPECT_LE(MinimumUnmatched(a, b, p), c.unmatched) << "trial " << trial;
  }
}

TEST(MinimumUnmatched, CountsWhatOneSideHasMoreOfPerClass) {
  // Two doors and a window annotated, one door and two plants seen: 1 door + 1 window + 2 plants.
  EXPECT_EQ(MinimumUnmatched(Sorted({{1, 3}, {1, 3}, {2, 5}}), Sorted({{1, 15.7}, {3, 2}, {3, 4}}), {}), 4u);
  EXPECT_EQ(MinimumUnmatched(AnnotatedTowards5(), DetectedTowards5(), {}), 3u);
}

}  // namespace
}  // namespace placegraph::mapping::localization
